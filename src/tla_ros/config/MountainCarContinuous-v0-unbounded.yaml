# MountainCarContinuous-v0 without a decision budget (the paper's Table 1 task, tau = 11), with the
# reference implementation's TLA settings. The Decision-Bounded task is MountainCarContinuous-v0.yaml.
#   roslaunch tla_ros train.launch env:=MountainCarContinuous-v0 config_file:=$(rospack find tla_ros)/config/MountainCarContinuous-v0-unbounded.yaml
env: MountainCarContinuous-v0
slow_period: 11           # tau
energy_penalty: 1.0       # p
consistency_penalty: 1.0  # j
decision_budget: -1       # unbounded
budget_penalty: 0.0
steps: 100000             # the paper's (the authors' code ran 500,000)
start_steps: 10000
eval_frequency: 2500
eval_episodes: 10
exploration_noise: 0.3    # also the gate's epsilon on this task
gate_epsilon: 0.3
batch_size: 256
replay_capacity: 1000000
discount: 0.99
polyak: 0.005
policy_noise: 0.2
noise_clip: 0.5
policy_frequency: 2
learning_rate: 0.0003
hidden: [400, 300]
gate_target: slow_critic
# Normalised AUC range (the bounds of an episode's return: -0.1 a^2 per step over 999 steps, +100 at the goal)
return_min: -99.9
return_max: 100
