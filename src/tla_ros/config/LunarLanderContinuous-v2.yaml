# LunarLanderContinuous-v2 as the paper's Decision-Bounded task (D = 70, tau = 12), with the
# reference implementation's TLA settings; other keys take their defaults (a run's config.yaml
# lists every key).
env: LunarLanderContinuous-v2
slow_period: 12           # tau
energy_penalty: 1.0       # p
consistency_penalty: 1.0  # j
decision_budget: 70       # D; no extra penalty when it runs out
budget_penalty: 0.0
steps: 500000             # the authors' code
start_steps: 10000
eval_frequency: 2500
eval_episodes: 10
exploration_noise: 0.1
gate_epsilon: 0.1
