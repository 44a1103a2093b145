// TempoRL's learning stream for its repeat network: when the repetition of one action over n
// steps ends (the next window starts, or the episode ends), one transition for every
// sub-segment [i, k) of it, n (n + 1) / 2 in all:
//   (s_i, a, s_k, sum_{m=i}^{k-1} discount^(m-i) r_m, choice k - i - 1),
// done only for the segments that end in a terminal state (a time-limit truncation bootstraps).
#pragma once

#include <vector>

#include "tla_core/common/observation.h"
#include "tla_core/tla/transition_builder.h"

namespace tla {

class RepetitionBuilder {
 public:
  RepetitionBuilder(double discount, int max_repeat);
  // Throws InvalidInput if the record would make a repetition longer than max_repeat or does not
  // start one at step 0.
  void check(const StepRecord& record) const;
  // Records must arrive in step order (check() first).
  std::vector<LearningTransition> add(const StepRecord& record);
  // No repetition in progress: the last record ended an episode (or none came yet).
  bool idle() const { return !active_; }

 private:
  void flush(bool terminal, std::vector<LearningTransition>& out);

  double discount_;
  int max_repeat_;
  bool active_ = false;
  Vector action_;
  std::vector<Vector> states_;  // s_0 .. s_n
  std::vector<double> rewards_;  // r_0 .. r_{n-1}
};

}  // namespace tla
