# Pendulum-v1 with the paper's TLA settings (paper appendix; reference implementation).
env: Pendulum-v1
slow_period: 6            # tau: the slow policy acts every 6 steps
energy_penalty: 1.0       # p
consistency_penalty: 1.0  # j
steps: 30000
start_steps: 1000
eval_frequency: 2500      # the code's value (the paper's table says 250)
eval_episodes: 10
exploration_noise: 0.1
gate_epsilon: 0.1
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
# Normalised AUC range (the bounds of an episode's return: 200 steps of reward in [-16.27, 0])
return_min: -3254.7
return_max: 0
