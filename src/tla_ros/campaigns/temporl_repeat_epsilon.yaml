# A labelled experiment after tier 1, not the reproduction's setting: TempoRL on InvertedPendulum-v2
# with no random repetitions (gate_epsilon 0, against the 0.1 of the paper and both original
# implementations); the action noise stays. In tier 1 TempoRL's training episodes here last about
# 30 steps on every seed (the longest 244 over 100k steps) where TD3's reach 1000 by 40k steps, and
# seeds 0, 2 and 4 balanced in evaluation and then fell. This asks whether the random repetitions
# are what ends the training episodes, and whether the greedy policy still falls without them.
#   rosrun tla_ros campaign $(rospack find tla_ros)/campaigns/temporl_repeat_epsilon.yaml
name: temporl_repeat_epsilon
groups:
  - envs: [InvertedPendulum-v2]
    variant: repeat-eps0
    algos: [temporl]
    seeds: [0, 2, 4]
    overrides: {gate_epsilon: 0}
