// The progress line a long run prints every few seconds, in tla_train and in the learner node
// alike: the step, the rate, the last evaluation's return, the ETA and where the time went.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string>

#include "tla_core/tla/learner_stats.h"

namespace tla {

class ProgressLine {
 public:
  // first_step and at_start: where this process starts (a resumed run's checkpoint). The rate,
  // and so the ETA, is over the last window_seconds: the random start steps run far faster than
  // the learning ones, and an average since the start promises the end too soon.
  ProgressLine(std::uint64_t first_step, std::uint64_t total_steps, const LearnerStats& at_start,
               double report_seconds = 10.0, double window_seconds = 60.0);

  // The line, when report_seconds have passed since the last one. wall: seconds since this
  // process started.
  std::optional<std::string> update(double wall, std::uint64_t step, const LearnerStats& stats,
                                    std::optional<double> last_eval_return);

  // Steps per second over the window, as of the last update (0 before two samples).
  double recent_rate() const;

 private:
  struct Sample {
    double wall;
    std::uint64_t step;
  };
  std::uint64_t total_steps_;
  double report_seconds_;
  double window_seconds_;
  std::deque<Sample> samples_;  // the window, oldest first
  double last_line_wall_ = 0.0;
  LearnerStats reported_;  // the learner's at the last line
};

}  // namespace tla
