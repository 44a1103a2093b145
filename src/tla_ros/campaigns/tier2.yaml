# Tier 2 of the paper's reproduction (issue 22): the locomotion tasks at the paper's 1M steps
# (TLA and TD3), and the Decision-Bounded lander (D = 70, all four algorithms).
#   rosrun tla_ros campaign $(rospack find tla_ros)/campaigns/tier2.yaml
name: tier2
groups:
  - envs: [Hopper-v2, Walker2d-v2, HalfCheetah-v2, Ant-v2]
    algos: [tla, td3]
    seeds: 3
  - envs: [LunarLanderContinuous-v2]
    variant: D70
    algos: [tla, td3, td3_ea, temporl]
    seeds: 3
