// How each algorithm starts a window, the one rule the trainer and the switch node share: which
// action the window holds (TLA and TD3-EA: the slow policy's; TempoRL: the fast policy's; TD3,
// with no slow layer: zeros, which anchor nothing), the gate's choice over it (the gate
// policy's, or the algorithm's fixed one when it has no gate, which draws no random number), and
// the window that choice opens (TempoRL holds the action for choice + 1 steps; the others hold
// it for slow_period steps with the fast layer open or closed).
#pragma once

#include "tla_core/agents/gate_policy.h"
#include "tla_core/tla/algorithm.h"
#include "tla_core/tla/switch.h"

namespace tla {

enum class HeldAction { kSlowPolicy, kFastPolicy, kZeros };

class WindowRule {
 public:
  explicit WindowRule(Algorithm algorithm) : algorithm_(algorithm) {}

  // Whose action the window holds: the policy that must act at the window's start.
  HeldAction held_action() const;
  // Chooses the gate for the held action and begins the window on tla_switch. Returns the choice
  // (for the gate state the switch node publishes).
  GateChoice begin(TlaSwitch& tla_switch, GateChooser& gate_policy, const Mlp& gate, const Observation& obs,
                   const Vector& held_action) const;

 private:
  Algorithm algorithm_;
};

}  // namespace tla
