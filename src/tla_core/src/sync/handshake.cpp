#include "tla_core/sync/handshake.h"

#include <iterator>

namespace tla {

void WeightsDemand::learned(std::uint64_t episode, int step, bool gate) { last_step_ = StepSeen{episode, step, gate}; }

std::optional<bool> WeightsDemand::window_open(const Observation& obs) const {
  if (!last_step_ || obs.mode == ActMode::kEval || last_step_->episode != obs.episode) return std::nullopt;
  if (last_step_->step > obs.step || last_step_->step / slow_period_ != obs.step / slow_period_) return std::nullopt;
  return last_step_->gate;
}

NetworkUse WeightsDemand::used_at(const Observation& obs) const {
  return networks_used_at(algorithm_, slow_period_, obs, window_open(obs));
}

NetworkUse WeightsDemand::at_observation(const Observation& obs, std::uint64_t learner_version) {
  const NetworkUse use = used_at(obs);
  if (!use.any() || obs.weights_version <= learner_version) return use;
  wanted_[obs.weights_version] |= use;
  if (wanted_.size() > kMaxWanted) wanted_.erase(std::prev(wanted_.end()));
  return NetworkUse{};
}

NetworkUse WeightsDemand::after_update(std::uint64_t learner_version) {
  NetworkUse wanted;
  while (!wanted_.empty() && wanted_.begin()->first <= learner_version) {
    wanted |= wanted_.begin()->second;
    wanted_.erase(wanted_.begin());
  }
  return wanted;
}

}  // namespace tla
