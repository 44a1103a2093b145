// The deployed controller's safety (deploy.launch): every command is clipped to the action
// limits of the run's config, and when no observation has come for observation_timeout seconds
// the controller sends the configured safe command instead (zeros, or the last command held)
// until observations return. The clock is the caller's (seconds, steady).
#pragma once

#include <optional>
#include <string>

#include "tla_core/common/types.h"

namespace tla {

class CommandWatchdog {
 public:
  enum class SafeCommand { kZeros, kHoldLast };
  // "zeros" or "hold"; throws InvalidInput naming safe_action otherwise.
  static SafeCommand safe_command_from_string(const std::string& text);

  // Throws InvalidInput naming observation_timeout unless it is finite and > 0, or the limits
  // unless low <= high, of one size, finite.
  CommandWatchdog(double observation_timeout, SafeCommand safe, Vector low, Vector high);

  // An observation came at `now`. Returns true when it ends a timeout (commanding resumes).
  bool observed(double now);
  // The controller's command, clipped to the limits; it is the one a hold repeats.
  Vector clipped(const Vector& command);

  struct Check {
    std::optional<Vector> safe;  // the command to send now, while timed out
    bool timed_out_now = false;  // the timeout began at this check (say so once)
  };
  // At `now`, on the caller's timer.
  Check check(double now);
  bool timed_out() const { return timed_out_; }
  // The configured safe command now: zeros, or the last command clipped.
  Vector safe_command() const;

 private:
  double timeout_;
  SafeCommand safe_;
  Vector low_;
  Vector high_;
  std::optional<double> last_observation_;
  std::optional<double> started_;  // the first check: the timeout also runs before any observation
  Vector last_command_;
  bool timed_out_ = false;
};

}  // namespace tla
