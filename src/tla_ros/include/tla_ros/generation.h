// The run's generation as one node has seen it (Observation.generation): it grows each time the
// run goes back to a checkpoint (after the learner restarted). A message of an older generation
// is stale and ignored; the first of a newer one tells the node to drop what it holds.
#pragma once

#include <cstdint>
#include <functional>

#include "tla_ros/node_health.h"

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
  // For a message of `generation`: false (counted as a repeat) for an older one; for a newer one,
  // on_newer runs first (the node drops what it holds) and the node's status reports it.
  bool admit(std::uint32_t generation, NodeHealth& health, const std::function<void()>& on_newer) {
    switch (see(generation)) {
      case Seen::kStale:
        health.count_duplicate();
        return false;
      case Seen::kNewer:
        on_newer();
        health.set_generation(current_);
        return true;
      case Seen::kCurrent:
        return true;
    }
    return true;
  }

 private:
  std::uint32_t current_ = 0;
};

}  // namespace tla_ros
