// Per-episode metrics: return, decisions, slow and fast steps, action repetition (per action
// dimension, then averaged), jerk per step, and multiply-accumulates of the passes actually run.
#pragma once

#include <cstdint>

#include "tla_core/common/observation.h"
#include "tla_core/metrics/decisions.h"

namespace tla {

struct EpisodeSummary {
  std::uint64_t episode = 0;
  bool evaluation = false;
  std::uint64_t total_steps = 0;
  double episode_return = 0.0;
  int length = 0;
  int decisions = 0;
  int slow_steps = 0;
  int fast_steps = 0;
  double action_repetition = 0.0;  // percent
  double jerk = 0.0;
  std::uint64_t macs = 0;
  bool terminal = false;
  bool truncated = false;
  int deadline_misses = 0;  // the asynchronous mode's: steps the sim applied the held action
};

class EpisodeMetrics {
 public:
  void reset();
  void add_step(const ExecutedAction& executed, double reward);
  // The first step has no previous action: it counts as no repetition and no jerk (the
  // reference code's a_{-1} = -100 artifact is not reproduced).
  EpisodeSummary summary() const;

 private:
  double return_ = 0.0;
  int length_ = 0;
  EpisodeCounts counts_;
  std::uint64_t macs_ = 0;
  double repeated_ = 0.0;    // sum over steps of the share of dimensions repeated
  double abs_change_ = 0.0;  // sum over steps of the mean abs change over dimensions
  Vector previous_;
};

}  // namespace tla
