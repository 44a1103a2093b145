#include "tla_core/tla/repetition_builder.h"

#include <string>

#include "tla_core/common/error.h"

namespace tla {

RepetitionBuilder::RepetitionBuilder(double discount, int max_repeat) : discount_(discount), max_repeat_(max_repeat) {
  if (max_repeat < 1) throw InvalidInput("max_repeat: expected >= 1, got " + std::to_string(max_repeat));
}

void RepetitionBuilder::check(const StepRecord& record) const {
  if (record.step == 0 && !record.window_start) {
    throw InvalidInput("window_start: expected true at step 0 (every episode starts a repetition)");
  }
  if (!record.window_start && active_ && static_cast<int>(rewards_.size()) >= max_repeat_) {
    throw InvalidInput("window_start: expected true after " + std::to_string(max_repeat_) +
                       " steps of one repetition (max_repeat)");
  }
}

void RepetitionBuilder::flush(bool terminal, std::vector<LearningTransition>& out) {
  if (!active_) return;
  const int n = static_cast<int>(rewards_.size());
  for (int i = 0; i < n; ++i) {
    double discounted = 0.0;
    double weight = 1.0;
    for (int k = i + 1; k <= n; ++k) {
      discounted += weight * rewards_[k - 1];
      weight *= discount_;
      LearningTransition t;
      t.state = states_[i];
      t.action = action_;
      t.next_state = states_[k];
      t.reward = static_cast<float>(discounted);
      t.done = terminal && k == n;
      t.choice = k - i - 1;
      out.push_back(std::move(t));
    }
  }
  active_ = false;
  states_.clear();
  rewards_.clear();
}

std::vector<LearningTransition> RepetitionBuilder::add(const StepRecord& record) {
  std::vector<LearningTransition> out;
  if (record.step == 0) active_ = false;
  if (record.window_start) {
    flush(false, out);
    active_ = true;
    action_ = record.action;
    states_.assign(1, record.state);
  }
  if (!active_) return out;  // the rest of a repetition whose start was not seen
  rewards_.push_back(record.reward);
  states_.push_back(record.next_state);
  if (record.terminal || record.truncated) flush(record.terminal, out);
  return out;
}

}  // namespace tla
