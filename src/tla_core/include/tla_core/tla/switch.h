// The TLA step logic shared by the in-process trainer and the switch node: windows of
// slow_period steps (or, for TempoRL, of the length the gate chose), the gate held for a window,
// which action is executed, the decision and MAC accounting of every step, and the per-step
// record handed to the learner.
//
// Training and evaluation episodes are kept in separate lanes, because the sim pauses a
// training episode (possibly mid-window) to run an evaluation and then resumes it.
#pragma once

#include <cstdint>
#include <optional>

#include "tla_core/common/observation.h"
#include "tla_core/metrics/decisions.h"

namespace tla {

inline bool is_window_start(int episode_step, int slow_period) { return episode_step % slow_period == 0; }

// Multiply-accumulates of the forward passes (one sample each) run at a window start (TLA: slow
// actor and gate; TempoRL: actor and repeat network) and at every step the fast layer acts.
struct MacCosts {
  std::uint64_t window_start = 0;
  std::uint64_t fast_step = 0;
};

class TlaSwitch {
 public:
  // chosen_lengths: windows last as long as begin_window says (TempoRL), not slow_period.
  TlaSwitch(int slow_period, MacCosts costs, bool chosen_lengths = false);

  int slow_period() const { return slow_period_; }
  // Whether a new window starts at this observation: every slow_period steps, or (chosen
  // lengths) when the last window has run out.
  bool window_due(const Observation& obs) const;
  // At a window start: the action held for the window (TLA's slow action) and the gate choice.
  void begin_window(const Observation& obs, const Vector& slow_action, bool open);
  // A window of `length` steps (chosen lengths only; 1 <= length). Throws InvalidInput otherwise.
  void begin_window(const Observation& obs, const Vector& held_action, bool open, int length);
  // Whether the fast policy must act on this observation (the window's gate).
  bool fast_active(const Observation& obs) const;
  bool has_window(const Observation& obs) const;
  // The executed action for the observation's step; fast_action is needed when the gate is open.
  // Throws InvalidInput if the step has no window or the fast action is missing.
  ExecutedAction execute(const Observation& obs, const Vector* fast_action);
  // The learner's record of the step executed last, once its post-step observation arrives.
  std::optional<StepRecord> complete(const Observation& next);
  EpisodeCounts counts(const Observation& obs) const;

 private:
  struct Lane {
    std::uint64_t episode = 0;
    bool has_window = false;
    int window_step = -1;
    int window_length = 0;
    Vector slow_action;
    bool open = false;
    EpisodeCounts counts;
    std::optional<StepRecord> pending;
  };
  Lane& lane(const Observation& obs) { return obs.mode == ActMode::kEval ? eval_ : train_; }
  const Lane& lane(const Observation& obs) const { return obs.mode == ActMode::kEval ? eval_ : train_; }

  int slow_period_;
  MacCosts costs_;
  bool chosen_lengths_;
  Lane train_;
  Lane eval_;
};

}  // namespace tla
