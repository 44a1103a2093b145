// When a run takes its checkpoints: at the first observation of the first training episode that
// starts at or after each multiple of `every` training steps (every = checkpoint_every, by
// default the evaluation period). Between episodes, so that no env is mid-episode and no window
// is open; and after the evaluation due at that step, which the sim runs before the training
// episode's first observation goes out. The trainer and every node that takes part in a
// checkpoint apply the same rule to the observations they see.
#pragma once

#include <cstdint>

#include "tla_core/common/observation.h"

namespace tla {

class CheckpointSchedule {
 public:
  explicit CheckpointSchedule(std::uint64_t every) : every_(every), next_(every) {}
  // Whether the observation the sim publishes to act on is a checkpoint's (never with every 0).
  bool due(const Observation& obs) const {
    return obs.act && obs.step == 0 && obs.mode != ActMode::kEval && due_at(obs.total_steps);
  }
  // Whether a training episode that starts after total_steps training steps takes one.
  bool due_at(std::uint64_t total_steps) const { return every_ > 0 && total_steps >= next_; }
  // After the checkpoint at total_steps: the next falls at the next multiple of every.
  void taken(std::uint64_t total_steps) {
    if (every_ > 0) next_ = (total_steps / every_ + 1) * every_;
  }
  std::uint64_t next() const { return next_; }

 private:
  std::uint64_t every_;
  std::uint64_t next_;
};

}  // namespace tla
