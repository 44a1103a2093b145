# A labelled experiment after tier 2, not the reproduction's setting: where the zero slow action
# goes on Hopper-v2. The paper zeroes the slow action when the fast policy acts on the
# multi-dimensional tasks and names the slow network's replay memory; the campaign's configs do
# that (zero_slow_action_when_fast) and keep, in the gate's windows, the noisy slow action the gate
# saw. The authors' code stores one slow-action variable in both buffers, so its gate may learn
# over zeros too (zero_slow_action_in_gate). In tier 2 Hopper TLA seed 1 stands on the alive bonus
# from 100k to 750k steps with the fast layer open on 10-16 % of its training steps, where seeds 0
# and 2 hop with it open on 33-41 % (`campaign describe results/Hopper-v2/tla/seed1 --every 50000`).
# The gate's values (`gate_values`, results/Walker2d-v2/READING.md) sit near what the slow layer alone
# earns. Its target bootstraps from the slow critic; a reading this tests: with the slow action zeroed
# in opened windows, that critic values the slow layer's own windows, and unzeroed, the opened ones too.
# Cells: Hopper-v2-gate-zero (both buffers zeroed) and Hopper-v2-unzeroed (neither). Seed 1 first:
#   rosrun tla_ros campaign $(rospack find tla_ros)/campaigns/tla_gate_zero_action.yaml --only '*/seed1'
name: tla_gate_zero_action
groups:
  - envs: [Hopper-v2]
    variant: gate-zero
    algos: [tla]
    seeds: [0, 1, 2]
    overrides: {zero_slow_action_in_gate: true}
  - envs: [Hopper-v2]
    variant: unzeroed
    algos: [tla]
    seeds: [0, 1, 2]
    overrides: {zero_slow_action_when_fast: false}
