// One evaluation: the mean (and spread) of the metrics of its deterministic episodes, and the
// normalised area under the evaluation-return curve up to it.
#pragma once

#include <cmath>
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
  double auc = std::nan("");  // normalised AUC of the curve so far; NaN without a return range
};

// The return range an env's AUC is normalised by (config keys return_min, return_max).
struct ReturnRange {
  double min = 0.0;
  double max = 0.0;
  bool defined() const { return max > min; }
};

// Area under the evaluation-return curve against training steps (trapezoids), each return first
// mapped to [0, 1] by the range (clamped), divided by the steps it spans: 1 for a run at the best
// return from its first evaluation on. One evaluation: its normalised return. NaN if the range
// is not defined or the curve is empty.
double normalised_auc(const std::vector<EvaluationResult>& curve, const ReturnRange& range);

EvaluationResult summarize_evaluation(const std::vector<EpisodeSummary>& episodes);

// Whether the evaluation made after `evaluated_at` training steps is the run's last: the one
// rule the sim, the learner and the recorder end a run by.
inline bool ends_run(std::uint64_t evaluated_at, std::uint64_t steps) { return evaluated_at >= steps; }

// Collects evaluation episodes and reports each evaluation when its last episode arrives.
class EvaluationCollector {
 public:
  explicit EvaluationCollector(int episodes_per_evaluation, ReturnRange range = {})
      : per_evaluation_(episodes_per_evaluation), range_(range) {}
  // Returns true when this episode completed an evaluation (then result() holds it). An
  // evaluation's episodes share its total_steps: one of another step drops those still pending.
  bool add(const EpisodeSummary& episode);
  const EvaluationResult& result() const { return result_; }
  const std::vector<EvaluationResult>& history() const { return history_; }

 private:
  int per_evaluation_;
  ReturnRange range_;
  std::vector<EpisodeSummary> pending_;
  EvaluationResult result_;
  std::vector<EvaluationResult> history_;
};

// progress.csv's header and rows: every column is a function of the run's episodes, so a run
// resumed from a checkpoint writes the same bytes as one never stopped (wall times go to
// timing.csv).
std::string csv_header();
std::string csv_row(const EvaluationResult& result);
// A fixed-width table of evaluation results, one row per label.
std::string format_table(const std::vector<std::string>& labels, const std::vector<EvaluationResult>& results);

}  // namespace tla
