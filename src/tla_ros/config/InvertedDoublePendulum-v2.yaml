# InvertedDoublePendulum-v2 with the paper's TLA settings (reference implementation); keys not listed take
# their defaults (TD3: batch 256, gamma 0.99, Polyak 0.005, 400-300 networks); a run's
# config.yaml lists every key.
env: InvertedDoublePendulum-v2
slow_period: 5            # tau
energy_penalty: 4.5       # p
consistency_penalty: 4.5  # j
# Where the paper and the authors' code give different budgets, every config takes the shorter
# (docs/environments.md, Budgets): here the code's 100,000; the paper's 1,000,000 runs as a
# labelled experiment. A normalised AUC compares only runs of the same budget.
steps: 100000          # the authors' code (the paper: 1,000,000)
start_steps: 1000
eval_frequency: 5000
eval_episodes: 10
exploration_noise: 0.1
gate_epsilon: 0.1
# Normalised AUC range (the bounds of an episode's return: at most 10 per step, 1000 steps)
return_min: 0
return_max: 10000
