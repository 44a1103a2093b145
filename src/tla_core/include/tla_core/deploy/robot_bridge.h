// The deployed controller's side facing the robot (deploy.launch's robot_bridge node): each
// robot observation becomes the next step of a deterministic episode for the trained policies,
// the switch's action for the newest step goes out as the command, clipped, and the watchdog
// sends the safe command while observations have stopped. Commanding can be turned off and on
// (the enable service). It keeps the observation-in to command-out latencies, by the layer that
// acted. Times are the caller's steady clock, in seconds.
#pragma once

#include <cstdint>
#include <optional>

#include "tla_core/common/observation.h"
#include "tla_core/deploy/command_watchdog.h"
#include "tla_core/metrics/latency.h"

namespace tla {

class RobotBridge {
 public:
  // Step numbers are ints: a robot that never times out would overflow one after 2^31 steps (25
  // days at 1 kHz), so an episode ends after this many, a round number well inside the range.
  static constexpr int kMaxEpisodeSteps = 1 << 30;

  RobotBridge(CommandWatchdog watchdog, bool enabled, int max_episode_steps = kMaxEpisodeSteps);

  // A robot observation (already adapted) at `now`: the observation the policies act on. After
  // a watchdog timeout, when asked (new_episode), or after max_episode_steps steps, it starts a
  // new episode at step 0, so that the controller's windows start afresh rather than hold an
  // action from before.
  Observation observe(const Vector& state, double now);
  void new_episode() { episode_started_ = false; }

  // The switch's action for (episode, step) at `now`: the command to send, clipped to the
  // limits, or nothing for an action of another step than the newest (late: the robot has
  // moved on), one for a step answered already, or while disabled.
  std::optional<Vector> on_action(std::uint64_t episode, int step, const Vector& action, bool fast, double now);

  // On the caller's timer: the safe command while no observation has come for the timeout.
  CommandWatchdog::Check check(double now) { return watchdog_.check(now); }
  bool timed_out() const { return watchdog_.timed_out(); }

  // Returns the safe command to send once when commanding stops, nothing otherwise.
  std::optional<Vector> set_enabled(bool enabled);
  bool enabled() const { return enabled_; }

  std::uint64_t episode() const { return episode_; }
  std::uint64_t observations() const { return observations_; }
  std::uint64_t commands() const { return commands_; }
  std::uint64_t late_actions() const { return late_actions_; }
  const LatencySamples& slow_latency() const { return slow_latency_; }
  const LatencySamples& fast_latency() const { return fast_latency_; }

 private:
  CommandWatchdog watchdog_;
  bool enabled_;
  int max_episode_steps_;
  bool episode_started_ = false;
  std::uint64_t episode_ = 0;
  int step_ = 0;  // of the newest observation
  std::optional<double> observed_at_;  // the newest observation's, until its command goes out
  std::uint64_t observations_ = 0;
  std::uint64_t commands_ = 0;
  std::uint64_t late_actions_ = 0;
  LatencySamples slow_latency_;
  LatencySamples fast_latency_;
};

}  // namespace tla
