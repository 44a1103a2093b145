// How far behind the learner the policies act in the asynchronous mode: for each transition,
// the learner's version when it stores the transition minus the version of the weights the step
// was acted with, as a histogram over bins 0, 1, 2-3, 4-7, ... (powers of two).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tla {

class PolicyLag {
 public:
  void add(std::uint64_t learner_version, std::uint64_t behaviour_version);
  // Counts per bin; bin i > 0 holds lags [2^(i-1), 2^i - 1].
  const std::vector<std::uint64_t>& bins() const { return bins_; }
  static std::string bin_label(std::size_t bin);
  std::uint64_t count() const { return count_; }
  double mean() const { return count_ ? static_cast<double>(sum_) / static_cast<double>(count_) : 0.0; }
  std::uint64_t max() const { return max_; }
  // "mean 2.3, max 9 (0: 120, 1: 40, 2-3: 31, 4-7: 8, 8-15: 1)"
  std::string summary() const;

 private:
  std::vector<std::uint64_t> bins_;
  std::uint64_t count_ = 0;
  std::uint64_t sum_ = 0;
  std::uint64_t max_ = 0;
};

}  // namespace tla
