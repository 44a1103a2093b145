# A labelled experiment after tier 1, not the reproduction's setting: TempoRL on InvertedPendulum-v2
# with its repeat network's learning rate at 3e-4, the actors' and critics' rate, instead of Adam's
# default 1e-3 that both original implementations use. In tier 1 TempoRL collapsed to one held
# action on three of four seeds; this asks whether the repeat network's step size is the cause.
#   rosrun tla_ros campaign $(rospack find tla_ros)/campaigns/temporl_repeat_lr.yaml --jobs 1
name: temporl_repeat_lr
groups:
  - envs: [InvertedPendulum-v2]
    variant: repeat-lr3e-4
    algos: [temporl]
    seeds: 3
    overrides: {repeat_learning_rate: 0.0003}
