#include "tla_core/run/progress_line.h"

#include <cstdio>

namespace tla {

ProgressLine::ProgressLine(std::uint64_t first_step, std::uint64_t total_steps, const LearnerStats& at_start,
                           double report_seconds, double window_seconds)
    : total_steps_(total_steps), report_seconds_(report_seconds), window_seconds_(window_seconds), reported_(at_start) {
  samples_.push_back({0.0, first_step});
}

double ProgressLine::recent_rate() const {
  if (samples_.size() < 2) return 0.0;
  const double seconds = samples_.back().wall - samples_.front().wall;
  return seconds > 0 ? static_cast<double>(samples_.back().step - samples_.front().step) / seconds : 0.0;
}

std::optional<std::string> ProgressLine::update(double wall, std::uint64_t step, const LearnerStats& stats,
                                                std::optional<double> last_eval_return) {
  if (wall - last_line_wall_ < report_seconds_) return std::nullopt;
  samples_.push_back({wall, step});
  // Keep one sample at or before the window's start, so the rate spans the whole window.
  while (samples_.size() > 2 && samples_[1].wall <= wall - window_seconds_) samples_.pop_front();
  const double rate = recent_rate();
  char eta[32] = "-";
  if (rate > 0 && step <= total_steps_) {
    std::snprintf(eta, sizeof(eta), "%.0f s", static_cast<double>(total_steps_ - step) / rate);
  }
  char eval[32] = "-";
  if (last_eval_return) std::snprintf(eval, sizeof(eval), "%.2f", *last_eval_return);
  const std::string recent = format_step_time(stats, wall - last_line_wall_, reported_);
  char line[384];
  std::snprintf(line, sizeof(line), "step %llu/%llu  %.1f steps/s  last eval %s  ETA %s  (%s)",
                static_cast<unsigned long long>(step), static_cast<unsigned long long>(total_steps_), rate, eval, eta,
                recent.c_str());
  last_line_wall_ = wall;
  reported_ = stats;
  return std::string(line);
}

}  // namespace tla
