// The run's generation as one node has seen it (Observation.generation): it grows each time the
// run goes back to a checkpoint (after the learner restarted). A message of an older generation
// is stale and ignored; the first of a newer one tells the node to drop what it holds.
#pragma once

#include <cstdint>

namespace tla_ros {

class Generation {
 public:
  enum class Seen { kCurrent, kStale, kNewer };
  Seen see(std::uint32_t generation) {
    if (generation < current_) return Seen::kStale;
    if (generation == current_) return Seen::kCurrent;
    current_ = generation;
    return Seen::kNewer;
  }
  std::uint32_t current() const { return current_; }

 private:
  std::uint32_t current_ = 0;
};

}  // namespace tla_ros
