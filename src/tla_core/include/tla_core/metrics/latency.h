// Latency samples and their percentiles (the deployed controller's observation-in to
// command-out time). Keeps the newest `capacity` samples, so a long deployment reports its
// recent behaviour in bounded memory.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tla {

class LatencySamples {
 public:
  explicit LatencySamples(std::size_t capacity = 10000);
  void add(double seconds);
  // The q-quantile (0 <= q <= 1, nearest rank) of the samples kept; 0 when there are none.
  double percentile(double q) const;
  std::size_t size() const { return samples_.size(); }
  // Samples added in all, including those no longer kept.
  std::uint64_t count() const { return count_; }

 private:
  std::vector<double> samples_;
  std::size_t capacity_;
  std::size_t next_ = 0;  // where the next sample goes once the buffer is full
  std::uint64_t count_ = 0;
};

}  // namespace tla
