// Turns per-step records into the three learning streams of TLA (as the reference code does):
// - fast: every step, r_f = R - g * j * mean|a - a_slow| / max_action;
// - slow and gate: one per window, started at -p * slow_period if the gate opened (charged in
//   full even if the episode ends inside the window), plus the sum over the window of R minus
//   the same consistency penalty. A window is stored when the next one starts (not done) or when
//   the episode ends (done only for a terminal state: a time-limit truncation bootstraps).
#pragma once

#include <vector>

#include "tla_core/common/observation.h"

namespace tla {

struct RewardConfig {
  int slow_period = 1;
  double energy_penalty = 0.0;       // p
  double consistency_penalty = 0.0;  // j
  float max_action = 1.0f;
  // Multi-dimensional tasks: store a zero slow action for windows the fast policy ran, in the
  // slow stream (the paper names the slow network's memory) and, with zero_slow_action_in_gate,
  // in the gate stream too (the authors' code keeps one slow-action variable for both).
  bool zero_slow_action_when_fast = false;
  bool zero_slow_action_in_gate = false;
};

struct LearningTransition {
  Vector state;
  Vector action;
  Vector next_state;
  float reward = 0.0f;
  bool done = false;
  int choice = 0;  // gate stream: 1 if the fast policy ran the window
};

struct BuiltTransitions {
  LearningTransition fast;
  std::vector<LearningTransition> slow;
  std::vector<LearningTransition> gate;
};

class TransitionBuilder {
 public:
  explicit TransitionBuilder(RewardConfig config);
  // Records must arrive in step order; a record at step 0 starts a new episode.
  BuiltTransitions add(const StepRecord& record);
  // No window in progress: the last record ended an episode (or none came yet).
  bool idle() const { return !window_.active; }

 private:
  struct Window {
    bool active = false;
    Vector state;
    Vector slow_action;
    bool open = false;
    // The window's shaped reward: the slow layer and the gate learn from the same one.
    double reward = 0.0;
  };
  void flush(const Vector& next_state, bool done, BuiltTransitions& out);

  RewardConfig config_;
  Window window_;
};

}  // namespace tla
