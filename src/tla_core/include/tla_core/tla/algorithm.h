// The algorithms that run through the TLA components, by the layers they use: TLA (slow policy,
// gate and fast policy), TD3 (the fast policy alone, a decision every step) and TD3-EA (the slow
// policy alone, repeating each action for slow_period steps). Absent layers draw no random
// numbers, run no forward passes and learn nothing.
#pragma once

#include <string>

namespace tla {

enum class Algorithm { kTla, kTd3, kTd3Ea };

struct Layers {
  bool slow = true;
  bool gate = true;
  bool fast = true;
};

// Throws InvalidInput listing the known names.
Algorithm algorithm_from_string(const std::string& name);
std::string to_string(Algorithm algorithm);
Layers layers_of(Algorithm algorithm);
// Steps per window: 1 for TD3 (it decides every step), slow_period otherwise.
int window_period(Algorithm algorithm, int slow_period);
// The gate's choice where there is no gate: TD3 always acts fast, TD3-EA never.
bool fixed_gate(Algorithm algorithm);

}  // namespace tla
