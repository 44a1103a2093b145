// One evaluation: the mean (and spread) of the metrics of its deterministic episodes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tla_core/metrics/episode_metrics.h"

namespace tla {

struct EvaluationResult {
  std::uint64_t total_steps = 0;
  int episodes = 0;
  double return_mean = 0.0;
  double return_std = 0.0;
  double length = 0.0;
  double decisions = 0.0;
  double slow_steps = 0.0;
  double fast_steps = 0.0;
  double action_repetition = 0.0;
  double jerk = 0.0;
  double macs = 0.0;
};

EvaluationResult summarize_evaluation(const std::vector<EpisodeSummary>& episodes);

// Collects evaluation episodes and reports each evaluation when its last episode arrives.
class EvaluationCollector {
 public:
  explicit EvaluationCollector(int episodes_per_evaluation) : per_evaluation_(episodes_per_evaluation) {}
  // Returns true when this episode completed an evaluation (then result() holds it).
  bool add(const EpisodeSummary& episode);
  const EvaluationResult& result() const { return result_; }
  const std::vector<EvaluationResult>& history() const { return history_; }

 private:
  int per_evaluation_;
  std::vector<EpisodeSummary> pending_;
  EvaluationResult result_;
  std::vector<EvaluationResult> history_;
};

std::string csv_header();
std::string csv_row(const EvaluationResult& result, double wall_seconds);
// A fixed-width table of evaluation results, one row per label.
std::string format_table(const std::vector<std::string>& labels, const std::vector<EvaluationResult>& results);

}  // namespace tla
