# Tier 1 of the paper's reproduction (issue 22): the classic-control tasks and the two balancing
# tasks, all four algorithms. Each run is tla_train on the env's config (src/tla_ros/config).
#   rosrun tla_ros campaign $(rospack find tla_ros)/campaigns/tier1.yaml
name: tier1
groups:
  - envs: [Pendulum-v1]
    algos: [tla, td3, td3_ea, temporl]
    seeds: 10
  - envs: [InvertedPendulum-v2, InvertedDoublePendulum-v2]
    algos: [tla, td3, td3_ea, temporl]
    seeds: 5
  - envs: [MountainCarContinuous-v0]          # the paper's Table 1 task: no decision budget
    config: MountainCarContinuous-v0-unbounded.yaml
    variant: unbounded
    algos: [tla, td3, td3_ea, temporl]
    seeds: 5
  - envs: [MountainCarContinuous-v0]          # the Decision-Bounded task, D = 200
    variant: D200
    algos: [tla, td3, td3_ea, temporl]
    seeds: 5
