# The paper's published results (10 seeds each), to compare the campaign's against: the final
# return (mean and std over seeds), normalised AUC, action repetition %, jerk per step, decisions
# and million MACs per episode, per env and algorithm. Source: the paper's tables, as transcribed
# in the project's shared reference (paper-results.md). TD3-EA has no column in these tables.
# steps: the paper's training budget for the env (reference-implementation.md), which its AUC is
# for. length: a cell's episode length where the paper's table gives it (an env of fixed length,
# an InvertedPendulum return of 1000 at one per step, or TD3's decisions, one per step: then a
# mean), for the jerk its code measures with a start at -100 (about 100/L per step).
Pendulum-v1:
  steps: 30000
  td3:     {return: -147.38, return_std: 29.68, auc: 0.85, repetition: 7.44, jerk: 1.02, decisions: 200, mmacs: 24.30, length: 200}
  temporl: {return: -149.38, return_std: 44.64, auc: 0.85, repetition: 34.94, jerk: 0.94, decisions: 139.39, mmacs: 34.14, length: 200}
  tla:     {return: -154.92, return_std: 31.97, auc: 0.87, repetition: 70.32, jerk: 0.62, decisions: 62.31, mmacs: 12.42, length: 200}
MountainCarContinuous-v0-unbounded:
  steps: 100000
  td3:     {return: 0, return_std: 0, auc: 0.19, repetition: 9.08, jerk: 0.1, decisions: 999, mmacs: 120.98, length: 999}
  temporl: {return: 84.56, return_std: 28.27, auc: 0.64, repetition: 75.99, jerk: 1.12, decisions: 116.47, mmacs: 28.60}
  tla:     {return: 93.88, return_std: 0.75, auc: 0.82, repetition: 91.4, jerk: 1.11, decisions: 10.6, mmacs: 2.54}
InvertedPendulum-v2: &inverted_pendulum
  steps: 1000000
  td3:     {return: 1000, return_std: 0, auc: 0.97, repetition: 1.12, jerk: 1.11, decisions: 1000, mmacs: 121.90, length: 1000}
  temporl: {return: 984.21, return_std: 47.37, auc: 0.77, repetition: 45.97, jerk: 1.62, decisions: 532.57, mmacs: 131.01}
  tla:     {return: 1000, return_std: 0, auc: 0.96, repetition: 88.82, jerk: 0.12, decisions: 111.79, mmacs: 26.05, length: 1000}
InvertedDoublePendulum-v2: &inverted_double_pendulum
  steps: 1000000
  td3:     {return: 9359.82, return_std: 0.07, auc: 0.96, repetition: 0.95, jerk: 0.1, decisions: 1000, mmacs: 124.70, length: 1000}
  temporl: {return: 9352.61, return_std: 2.20, auc: 0.94, repetition: 14.9, jerk: 0.61, decisions: 850.95, mmacs: 213.59}
  tla:     {return: 9356.67, return_std: 1.23, auc: 0.92, repetition: 75.22, jerk: 0.14, decisions: 247.76, mmacs: 57.46}
Hopper-v2:
  steps: 1000000
  td3:     {return: 3439.12, return_std: 120.98, auc: 0.66, repetition: 2.51, jerk: 0.46, decisions: 998.99, mmacs: 125.17, length: 998.99}
  temporl: {return: 2607.86, return_std: 342.23, auc: 0.43, repetition: 64.99, jerk: 0.4, decisions: 269.85, mmacs: 68.43}
  tla:     {return: 3458.22, return_std: 117.92, auc: 0.75, repetition: 57.22, jerk: 0.25, decisions: 423.91, mmacs: 72.02}
Walker2d-v2:
  steps: 1000000
  td3:     {return: 4223.47, return_std: 543.6, auc: 0.56, repetition: 2.14, jerk: 0.27, decisions: 988.17, mmacs: 127.08, length: 988.17}
  temporl: {return: 4581.69, return_std: 561.95, auc: 0.52, repetition: 69.47, jerk: 0.2, decisions: 297.4, mmacs: 77.29}
  tla:     {return: 3878.41, return_std: 493.97, auc: 0.53, repetition: 47.45, jerk: 0.21, decisions: 513.12, mmacs: 92.07}
Ant-v2:
  steps: 1000000
  td3:     {return: 5131.90, return_std: 687.00, auc: 0.60, repetition: 0.82, jerk: 0.43, decisions: 960.57, mmacs: 160.22, length: 960.57}
  temporl: {return: 3507.85, return_std: 579.95, auc: 0.33, repetition: 22.01, jerk: 0.39, decisions: 741.22, mmacs: 248.53}
  tla:     {return: 5163.54, return_std: 573.19, auc: 0.52, repetition: 12.68, jerk: 0.38, decisions: 860.21, mmacs: 243.22}
HalfCheetah-v2:
  steps: 1000000
  td3:     {return: 10352.58, return_std: 947.69, auc: 0.79, repetition: 5.64, jerk: 0.8, decisions: 1000, mmacs: 128.60, length: 1000}
  temporl: {return: 6627.74, return_std: 2500.78, auc: 0.50, repetition: 14.07, jerk: 0.65, decisions: 889.57, mmacs: 230.13, length: 1000}
  tla:     {return: 9571.99, return_std: 1816.02, auc: 0.58, repetition: 18.05, jerk: 0.67, decisions: 831.42, mmacs: 182.35, length: 1000}
# Tier 3's cells at the paper's 1,000,000 steps (campaigns/tier3.yaml): the paper's figures are
# for that budget, so the same ones.
InvertedPendulum-v2-1M: *inverted_pendulum
InvertedDoublePendulum-v2-1M: *inverted_double_pendulum
