# Tier 3 of the paper's reproduction (issue 22), as time allows. First TLA on the two balancing
# tasks at the paper's 1,000,000 steps: tier 1 runs them at the authors' code's 100,000, and the
# paper's TLA "almost never activates the fast network" on InvertedPendulum (111.79 decisions per
# episode) where our 100k runs decide about twice as often, so the budget may be what decides the
# gate. The cells are <env>-1M; the paper's figures are for this budget. Then TempoRL and TD3-EA on
# the four locomotion tasks, which tier 2 runs with TLA and TD3 only.
#   rosrun tla_ros campaign $(rospack find tla_ros)/campaigns/tier3.yaml --jobs 1 --only '*-1M/*'
name: tier3
groups:
  - envs: [InvertedPendulum-v2, InvertedDoublePendulum-v2]
    variant: 1M
    algos: [tla]
    seeds: 3
    overrides: {steps: 1000000}
  - envs: [Hopper-v2, Walker2d-v2, HalfCheetah-v2, Ant-v2]
    algos: [temporl, td3_ea]
    seeds: 3
