# Gridworld-Combined as the paper's Decision-Bounded gridworld (D = 60, penalty -100 when the budget
# runs out), for the tabular agents: algo q, q_ea or tla_tabular (layout: docs/gridworlds.md).
env: Gridworld-Combined
algo: tla_tabular
slow_period: 4            # the repetition of extended-action Q-learning and of TLA's slow layer
energy_penalty: 1.0       # p
consistency_penalty: 0.0  # j: no consistency penalty for discrete actions
decision_budget: 60
budget_penalty: -100
steps: 3000000          # 75-step paths
start_steps: 0            # Q-values start at 0; epsilon-greedy from the first step
eval_frequency: 100000
eval_episodes: 1          # the env and the greedy policies are deterministic
tabular_learning_rate: 0.05  # alpha (see docs/experiments.md for the sweep)
tabular_epsilon: 0.1        # more exploration than the small grids (see docs/experiments.md for the sweep)
gate_epsilon: 0.1
discount: 0.99
# Normalised AUC range (worst: 60 slow windows of 4 steps and the budget penalty; best: the optimal path)
return_min: -340
return_max: -75
