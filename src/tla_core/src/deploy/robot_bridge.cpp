#include "tla_core/deploy/robot_bridge.h"

#include <string>
#include <utility>

#include "tla_core/common/error.h"

namespace tla {

RobotBridge::RobotBridge(CommandWatchdog watchdog, bool enabled, int max_episode_steps)
    : watchdog_(std::move(watchdog)), enabled_(enabled), max_episode_steps_(max_episode_steps) {
  if (max_episode_steps_ < 1) {
    throw InvalidInput("max_episode_steps: expected at least 1, got " + std::to_string(max_episode_steps_));
  }
}

Observation RobotBridge::observe(const Vector& state, double now) {
  if (watchdog_.observed(now)) episode_started_ = false;
  if (episode_started_ && step_ + 1 >= max_episode_steps_) episode_started_ = false;
  if (episode_started_) {
    ++step_;
  } else {
    if (observations_ > 0) ++episode_;
    step_ = 0;
    episode_started_ = true;
  }
  ++observations_;
  observed_at_ = now;
  Observation obs;
  obs.episode = episode_;
  obs.step = step_;
  obs.state = state;
  obs.mode = ActMode::kEval;
  obs.act = true;
  // The deployed weights are loaded once, at version 0, and stay current for every step.
  obs.weights_version = 0;
  return obs;
}

std::optional<Vector> RobotBridge::on_action(std::uint64_t episode, int step, const Vector& action, bool fast,
                                             double now) {
  if (episode != episode_ || step != step_ || !observed_at_) {
    // An older step's, or the newest answered again (the same action: nothing to send).
    if (episode != episode_ || step != step_) ++late_actions_;
    return std::nullopt;
  }
  if (!action.allFinite()) throw InvalidInput("action: expected finite values");
  const Vector command = watchdog_.clipped(action);  // throws for a wrong size, keeping the step open
  (fast ? fast_latency_ : slow_latency_).add(now - *observed_at_);
  observed_at_.reset();
  if (!enabled_) return std::nullopt;
  ++commands_;
  return command;
}

std::optional<Vector> RobotBridge::set_enabled(bool enabled) {
  const bool stopping = enabled_ && !enabled;
  enabled_ = enabled;
  if (stopping) return watchdog_.safe_command();
  return std::nullopt;
}

}  // namespace tla
