# A labelled experiment after tier 2, not the reproduction's setting: the gate trained as the paper
# says, by Deep Q-learning on its own target network, r + not_done * discount * max_g Q'(s',
# pi_slow'(s'), g), where the campaign follows the authors' code, whose gate bootstraps from the
# slow TD3's target critic (gate_target: slow_critic; reference-implementation.md). The gate's
# values (`gate_values`, results/Walker2d-v2/READING.md and results/HalfCheetah-v2/READING.md) read
# as the code's target makes them: on Walker2d seed 2 they stay near what the slow layer alone goes
# on to earn, a fifth of what the gated policy earns: a reading this tests is that each window is
# priced as if the slow layer acted alone after it. A DQN target values the gate's own policy. Cells:
# <env>-gate-dqn, on the four locomotion tasks, where TLA is more than one of the paper's std
# below it (Ant added when its first TLA seed, 644.15, read the same way: results/Ant-v2/READING.md).
# Hopper seed 1 (tier 2's worst) first:
#   rosrun tla_ros campaign $(rospack find tla_ros)/campaigns/tla_gate_dqn.yaml --only 'Hopper-v2-gate-dqn/tla/seed1'
name: tla_gate_dqn
groups:
  - envs: [Hopper-v2, Walker2d-v2, HalfCheetah-v2, Ant-v2]
    variant: gate-dqn
    algos: [tla]
    seeds: [0, 1, 2]
    overrides: {gate_target: dqn}
