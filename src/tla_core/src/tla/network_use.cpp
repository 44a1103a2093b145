#include "tla_core/tla/network_use.h"

#include "tla_core/tla/switch.h"

namespace tla {

NetworkUse& NetworkUse::operator|=(const NetworkUse& other) {
  slow = slow || other.slow;
  gate = gate || other.gate;
  fast = fast || other.fast;
  return *this;
}

NetworkUse networks_used_at(Algorithm algorithm, int slow_period, const Observation& obs,
                            std::optional<bool> window_open) {
  if (!obs.act || obs.mode == ActMode::kWarmup) return {};
  const Layers layers = layers_of(algorithm);
  // TempoRL's window starts are its gate's choice, which the learner does not see.
  if (gate_chooses_repeat(algorithm) || is_window_start(obs.step, window_period(algorithm, slow_period))) {
    return {layers.slow, layers.gate, layers.fast};
  }
  return {false, false, layers.fast && window_open.value_or(true)};
}

}  // namespace tla
