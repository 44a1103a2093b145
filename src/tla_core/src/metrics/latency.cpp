#include "tla_core/metrics/latency.h"

#include <algorithm>
#include <cmath>

#include "tla_core/common/error.h"

namespace tla {

LatencySamples::LatencySamples(std::size_t capacity) : capacity_(capacity) {
  if (capacity_ == 0) throw InvalidInput("latency capacity: expected at least 1 sample");
  samples_.reserve(capacity_);
}

void LatencySamples::add(double seconds) {
  ++count_;
  if (samples_.size() < capacity_) {
    samples_.push_back(seconds);
    return;
  }
  samples_[next_] = seconds;
  next_ = (next_ + 1) % capacity_;
}

double LatencySamples::percentile(double q) const {
  if (samples_.empty()) return 0.0;
  std::vector<double> sorted = samples_;
  const double clamped = std::clamp(q, 0.0, 1.0);
  // Nearest rank: the smallest sample with at least q of the samples at or below it.
  const auto rank = static_cast<std::size_t>(std::ceil(clamped * static_cast<double>(sorted.size())));
  const std::size_t at = rank == 0 ? 0 : rank - 1;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(at), sorted.end());
  return sorted[at];
}

}  // namespace tla
