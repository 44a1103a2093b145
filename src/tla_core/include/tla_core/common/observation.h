// The values that cross between the sim, the policies, the switch and the learner, as plain
// structs (the ROS messages carry the same fields).
#pragma once

#include <cstdint>

#include "tla_core/common/types.h"

namespace tla {

// How the policies act on an observation.
enum class ActMode : std::uint8_t { kWarmup = 0, kExplore = 1, kEval = 2 };

struct Observation {
  std::uint64_t episode = 0;
  int step = 0;
  Vector state;
  double reward = 0.0;
  bool terminal = false;
  bool truncated = false;
  int decisions_left = -1;
  ActMode mode = ActMode::kWarmup;
  bool act = true;
  std::uint64_t total_steps = 0;
  std::uint64_t weights_version = 0;
  bool ended() const { return terminal || truncated; }
};

// The action the switch sends to the env, with the decision accounting of choosing it.
struct ExecutedAction {
  std::uint64_t episode = 0;
  int step = 0;
  Vector action;
  bool window_start = false;  // the slow policy (and the gate) ran at this step
  bool fast = false;          // the fast policy chose it
  bool decision = false;      // choosing it took a new decision
  int repeat = 0;             // steps this decision holds the action for (0: no decision here)
  std::uint64_t macs = 0;
};

// One env step as the learner sees it.
struct StepRecord {
  std::uint64_t episode = 0;
  int step = 0;
  std::uint64_t total_step = 0;
  bool window_start = false;  // a window (and, for TempoRL, a repetition) starts at this step
  Vector state;
  Vector slow_action;  // the action the window holds
  Vector fast_action;  // empty when the gate is closed
  bool gate = false;
  Vector action;
  double reward = 0.0;
  Vector next_state;
  bool terminal = false;
  bool truncated = false;
  // The actor group whose step sequence it belongs to (several feed one learner in the
  // asynchronous mode); each group's records arrive in step order.
  std::uint32_t actor = 0;
};

}  // namespace tla
