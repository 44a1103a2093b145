// The algorithms that run through the TLA components, by the layers they use: TLA (slow policy,
// gate and fast policy), TD3 (the fast policy alone, a decision every step), TD3-EA (the slow
// policy alone, repeating each action for slow_period steps) and TempoRL (the fast policy
// decides an action, and the gate network, over (state, action), chooses how many steps to
// repeat it). The tabular agents of the gridworlds mirror the first three with Q-tables:
// Q-learning (like TD3, one decision per step), extended-action Q-learning (like TD3-EA) and
// tabular TLA. Absent layers draw no random numbers, run no forward passes and learn nothing.
#pragma once

#include <string>

namespace tla {

enum class Algorithm { kTla, kTd3, kTd3Ea, kTempoRl, kQ, kQEa, kTlaTabular };

struct Layers {
  bool slow = true;
  bool gate = true;
  bool fast = true;
};

// Throws InvalidInput listing the known names.
Algorithm algorithm_from_string(const std::string& name);
std::string to_string(Algorithm algorithm);
Layers layers_of(Algorithm algorithm);
// Steps per fixed window: 1 for TD3 (it decides every step), slow_period for TLA and TD3-EA;
// TempoRL's windows are as long as its gate chooses, at most slow_period by default.
int window_period(Algorithm algorithm, int slow_period);
// The gate's choice where there is no gate: TD3 always acts fast, TD3-EA never.
bool fixed_gate(Algorithm algorithm);
// TempoRL: the gate chooses the window's length (its output i means i + 1 steps) for an action
// the fast policy chose at the window start, instead of opening the fast layer.
bool gate_chooses_repeat(Algorithm algorithm);
// Q-tables over discrete states and actions (the gridworlds) instead of networks.
bool is_tabular(Algorithm algorithm);

}  // namespace tla
