#include "tla_core/metrics/policy_lag.h"

#include <algorithm>
#include <cstdio>

namespace tla {

void PolicyLag::add(std::uint64_t learner_version, std::uint64_t behaviour_version) {
  // A behaviour version ahead of the learner's cannot come from this learner: it counts as lag 0.
  const std::uint64_t lag = learner_version > behaviour_version ? learner_version - behaviour_version : 0;
  std::size_t bin = 0;
  while ((std::uint64_t{1} << bin) <= lag) ++bin;
  if (bins_.size() <= bin) bins_.resize(bin + 1, 0);
  ++bins_[bin];
  ++count_;
  sum_ += lag;
  max_ = std::max(max_, lag);
}

std::string PolicyLag::bin_label(std::size_t bin) {
  if (bin == 0) return "0";
  if (bin == 1) return "1";
  const std::uint64_t low = std::uint64_t{1} << (bin - 1);
  return std::to_string(low) + "-" + std::to_string(2 * low - 1);
}

std::string PolicyLag::summary() const {
  char head[64];
  std::snprintf(head, sizeof(head), "mean %.1f, max %llu", mean(), static_cast<unsigned long long>(max_));
  std::string text = head;
  std::string sep = " (";
  for (std::size_t i = 0; i < bins_.size(); ++i) {
    if (bins_[i] == 0) continue;
    text += sep + bin_label(i) + ": " + std::to_string(bins_[i]);
    sep = ", ";
  }
  return count_ ? text + ")" : text;
}

}  // namespace tla
