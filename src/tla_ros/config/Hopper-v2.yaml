# Hopper-v2 with the paper's TLA settings (reference implementation); keys not listed take
# their defaults (TD3: batch 256, gamma 0.99, Polyak 0.005, 400-300 networks); a run's
# config.yaml lists every key.
env: Hopper-v2
slow_period: 9            # tau
energy_penalty: 1.0       # p
consistency_penalty: 0.0  # j
steps: 1000000          # the paper's
start_steps: 20000
eval_frequency: 5000
eval_episodes: 10
exploration_noise: 0.1
gate_epsilon: 0.1
zero_slow_action_when_fast: true  # multi-dimensional actions: the paper zeroes the slow action under the fast policy
zero_slow_action_in_gate: false  # true: in the gate's windows too, as one slow-action variable would
