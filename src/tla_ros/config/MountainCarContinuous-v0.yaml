# MountainCarContinuous-v0 as the paper's Decision-Bounded task (D = 200, tau = 11), with the
# reference implementation's TLA settings.
env: MountainCarContinuous-v0
slow_period: 11           # tau
energy_penalty: 1.0       # p
consistency_penalty: 1.0  # j
decision_budget: 200      # D; no extra penalty when it runs out
budget_penalty: 0.0
# The run's protocol is the paper's (its tables were measured with it): its length, warm-up and
# evaluation period. The authors' code used 500,000 steps, 1,000 start steps and evaluation every
# 5,000.
steps: 100000             # the paper's
start_steps: 10000        # the paper's (the code's: 1,000)
eval_frequency: 2500      # the paper's (the code's: 5,000)
eval_episodes: 10
# The exploration is the authors' code's: 0.3 action noise and gate epsilon for this task alone.
# The paper's appendix gives 0.1 for every env; the code's value is the one set for MountainCar,
# whose reward is found only by exploring up the hill, so it is the more likely source of the
# paper's MountainCar numbers.
exploration_noise: 0.3    # the authors' code (the paper's appendix: 0.1)
gate_epsilon: 0.3         # the authors' code (the paper's appendix: 0.1); TempoRL's repeat ε too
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
