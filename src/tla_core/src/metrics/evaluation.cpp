#include "tla_core/metrics/evaluation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tla {

EvaluationResult summarize_evaluation(const std::vector<EpisodeSummary>& episodes) {
  EvaluationResult r;
  r.episodes = static_cast<int>(episodes.size());
  if (episodes.empty()) return r;
  for (const auto& e : episodes) {
    r.total_steps = e.total_steps;
    r.return_mean += e.episode_return;
    r.length += e.length;
    r.decisions += e.decisions;
    r.slow_steps += e.slow_steps;
    r.fast_steps += e.fast_steps;
    r.action_repetition += e.action_repetition;
    r.jerk += e.jerk;
    r.macs += static_cast<double>(e.macs);
  }
  const double n = static_cast<double>(episodes.size());
  r.return_mean /= n;
  r.length /= n;
  r.decisions /= n;
  r.slow_steps /= n;
  r.fast_steps /= n;
  r.action_repetition /= n;
  r.jerk /= n;
  r.macs /= n;
  double var = 0.0;
  for (const auto& e : episodes) var += (e.episode_return - r.return_mean) * (e.episode_return - r.return_mean);
  r.return_std = std::sqrt(var / n);
  return r;
}

double normalised_auc(const std::vector<EvaluationResult>& curve, const ReturnRange& range) {
  if (!range.defined() || curve.empty()) return std::nan("");
  const auto normalised = [&](const EvaluationResult& r) {
    return std::clamp((r.return_mean - range.min) / (range.max - range.min), 0.0, 1.0);
  };
  if (curve.size() == 1) return normalised(curve.front());
  double area = 0.0;
  for (std::size_t i = 1; i < curve.size(); ++i) {
    const double span = static_cast<double>(curve[i].total_steps) - static_cast<double>(curve[i - 1].total_steps);
    area += 0.5 * (normalised(curve[i]) + normalised(curve[i - 1])) * span;
  }
  const double steps = static_cast<double>(curve.back().total_steps) - static_cast<double>(curve.front().total_steps);
  return steps > 0 ? area / steps : normalised(curve.back());
}

bool EvaluationCollector::add(const EpisodeSummary& episode) {
  if (!episode.evaluation) return false;
  // An evaluation some of whose episodes never came (the asynchronous mode's learner restarted
  // in it): the next one's first episode drops it rather than completing it.
  if (!pending_.empty() && pending_.front().total_steps != episode.total_steps) pending_.clear();
  pending_.push_back(episode);
  if (static_cast<int>(pending_.size()) < per_evaluation_) return false;
  result_ = summarize_evaluation(pending_);
  history_.push_back(result_);
  result_.auc = history_.back().auc = normalised_auc(history_, range_);
  pending_.clear();
  return true;
}

std::string csv_header() {
  return "total_steps,return_mean,return_std,length,decisions,slow_steps,fast_steps,action_repetition,jerk,macs,"
         "auc\n";
}

std::string csv_row(const EvaluationResult& r) {
  char line[512];
  std::snprintf(line, sizeof(line), "%llu,%.6f,%.6f,%.3f,%.3f,%.3f,%.3f,%.4f,%.6f,%.1f,%.4f\n",
                static_cast<unsigned long long>(r.total_steps), r.return_mean, r.return_std, r.length, r.decisions,
                r.slow_steps, r.fast_steps, r.action_repetition, r.jerk, r.macs, r.auc);
  return line;
}

std::string format_table(const std::vector<std::string>& labels, const std::vector<EvaluationResult>& results) {
  std::string out;
  char line[1024];
  int width = 24;  // the label column fits the longest label
  for (const auto& label : labels) width = std::max(width, static_cast<int>(std::min<std::size_t>(label.size(), 200)));
  std::snprintf(line, sizeof(line), "%-*s %8s %10s %9s %10s %10s %10s %9s %9s %10s %7s\n", width, "run", "episodes",
                "return", "(std)", "decisions", "fast_steps", "repeat_%", "jerk", "MMACs", "length", "AUC");
  out += line;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    std::snprintf(line, sizeof(line), "%-*s %8d %10.2f %9.2f %10.2f %10.2f %10.2f %9.4f %9.3f %10.1f %7.3f\n",
                  width, labels[i].substr(0, 200).c_str(), r.episodes, r.return_mean, r.return_std, r.decisions, r.fast_steps,
                  r.action_repetition, r.jerk, r.macs / 1e6, r.length, r.auc);
    out += line;
  }
  return out;
}

}  // namespace tla
