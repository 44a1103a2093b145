// The sim of the asynchronous mode: the env steps at every tick of a fixed-rate clock whether
// or not the action has come. The switch offers its action for the observation being acted on;
// at the tick the sim steps with it, or, when none came in time, with the held action (the
// episode's last executed action, zeros at its first step) and counts a missed deadline, in
// total and in the summary of the episode it fell in. The clock itself is the caller's (a ROS
// timer in the sim node, run/control_clock.h in process).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "tla_core/run/sim_driver.h"

namespace tla {

class ClockedSim {
 public:
  // Steps `driver`, which must outlive it.
  explicit ClockedSim(SimDriver& driver) : driver_(driver) {}

  // An action for the observation being acted on is kept for the next tick (a second one for
  // the same step replaces it). Returns false, keeping nothing, for an action of another step:
  // it came after its deadline (or before its observation). Throws InvalidInput for one whose
  // values the env rejects (size, non-finite), whatever its step.
  bool offer(const ExecutedAction& action);

  struct Tick {
    std::vector<SimEvent> events;
    // The action applied when the deadline was missed (empty: the offered one was applied).
    Vector held_action;
  };
  // At the deadline of the step being acted on. Does nothing when the run has finished or the
  // current observation is not to be acted on.
  Tick tick();

  std::uint64_t deadline_misses() const { return deadline_misses_; }
  std::uint64_t late_actions() const { return late_actions_; }

 private:
  SimDriver& driver_;
  std::optional<ExecutedAction> offered_;
  // The last executed action, by episode: a training episode an evaluation paused keeps its own.
  std::map<std::uint64_t, Vector> last_executed_;
  std::map<std::uint64_t, int> episode_misses_;
  std::uint64_t deadline_misses_ = 0;
  std::uint64_t late_actions_ = 0;
};

}  // namespace tla
