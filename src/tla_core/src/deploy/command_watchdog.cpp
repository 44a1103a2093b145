#include "tla_core/deploy/command_watchdog.h"

#include <cmath>
#include <utility>

#include "tla_core/common/error.h"

namespace tla {

CommandWatchdog::SafeCommand CommandWatchdog::safe_command_from_string(const std::string& text) {
  if (text == "zeros") return SafeCommand::kZeros;
  if (text == "hold") return SafeCommand::kHoldLast;
  throw InvalidInput("safe_action: expected zeros or hold, got '" + text + "'");
}

CommandWatchdog::CommandWatchdog(double observation_timeout, SafeCommand safe, Vector low, Vector high)
    : timeout_(observation_timeout), safe_(safe), low_(std::move(low)), high_(std::move(high)) {
  if (!std::isfinite(timeout_) || timeout_ <= 0) {
    throw InvalidInput("observation_timeout: expected seconds > 0, got " + std::to_string(observation_timeout));
  }
  if (low_.size() != high_.size() || low_.size() == 0 || !low_.allFinite() || !high_.allFinite() ||
      (low_.array() > high_.array()).any()) {
    throw InvalidInput("action limits: expected finite low <= high of one size");
  }
  last_command_ = Vector::Zero(low_.size());
}

bool CommandWatchdog::observed(double now) {
  last_observation_ = now;
  const bool resumed = timed_out_;
  timed_out_ = false;
  return resumed;
}

Vector CommandWatchdog::clipped(const Vector& command) {
  if (command.size() != low_.size()) {
    throw InvalidInput("command: expected " + std::to_string(low_.size()) + " values, got " +
                       std::to_string(command.size()));
  }
  last_command_ = command.cwiseMax(low_).cwiseMin(high_);
  return last_command_;
}

CommandWatchdog::Check CommandWatchdog::check(double now) {
  if (!started_) started_ = now;
  Check out;
  const double since = now - (last_observation_ ? *last_observation_ : *started_);
  if (since < timeout_) return out;
  out.timed_out_now = !timed_out_;
  timed_out_ = true;
  out.safe = safe_command();
  return out;
}

Vector CommandWatchdog::safe_command() const {
  return safe_ == SafeCommand::kZeros ? Vector(Vector::Zero(low_.size())) : last_command_;
}

}  // namespace tla
