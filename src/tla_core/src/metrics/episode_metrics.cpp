#include "tla_core/metrics/episode_metrics.h"

namespace tla {

void EpisodeMetrics::reset() { *this = EpisodeMetrics(); }

void EpisodeMetrics::add_step(const ExecutedAction& executed, double reward) {
  return_ += reward;
  ++length_;
  counts_.add(executed);
  macs_ += executed.macs;
  const Vector& a = executed.action;
  if (previous_.size() == a.size() && a.size() > 0) {
    const auto dims = static_cast<double>(a.size());
    repeated_ += static_cast<double>((a.array() == previous_.array()).count()) / dims;
    abs_change_ += static_cast<double>((a - previous_).cwiseAbs().sum()) / dims;
  }
  previous_ = a;
}

EpisodeSummary EpisodeMetrics::summary() const {
  EpisodeSummary s;
  s.episode_return = return_;
  s.length = length_;
  s.decisions = counts_.decisions;
  s.slow_steps = counts_.slow_steps;
  s.fast_steps = counts_.fast_steps;
  s.macs = macs_;
  if (length_ > 0) {
    s.action_repetition = 100.0 * repeated_ / length_;
    s.jerk = abs_change_ / length_;
  }
  return s;
}

}  // namespace tla
