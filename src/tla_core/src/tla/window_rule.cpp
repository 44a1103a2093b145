#include "tla_core/tla/window_rule.h"

namespace tla {

HeldAction WindowRule::held_action() const {
  if (gate_chooses_repeat(algorithm_)) return HeldAction::kFastPolicy;
  return layers_of(algorithm_).slow ? HeldAction::kSlowPolicy : HeldAction::kZeros;
}

GateChoice WindowRule::begin(TlaSwitch& tla_switch, GateChooser& gate_policy, const Mlp& gate, const Observation& obs,
                             const Vector& held_action) const {
  GateChoice choice;
  if (layers_of(algorithm_).gate) {
    choice = gate_policy.choose(gate, obs, held_action);
  } else {
    choice.open = fixed_gate(algorithm_);
    choice.choice = choice.open ? 1 : 0;
  }
  if (gate_chooses_repeat(algorithm_)) {
    tla_switch.begin_window(obs, held_action, false, choice.choice + 1);
  } else {
    tla_switch.begin_window(obs, held_action, choice.open);
  }
  return choice;
}

}  // namespace tla
