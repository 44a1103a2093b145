// Fixed-capacity ring buffer of transitions in float32, sampled uniformly with replacement.
// One buffer serves TD3 (state, action, next state, reward, not_done) and the gate, which also
// stores its discrete choice.
#pragma once

#include <cstdint>
#include <vector>

#include "tla_core/common/rng.h"
#include "tla_core/common/types.h"

namespace tla {

struct TransitionBatch {
  Matrix state;       // state_dim x B
  Matrix action;      // action_dim x B
  Matrix next_state;  // state_dim x B
  Matrix reward;      // 1 x B
  Matrix not_done;    // 1 x B
  std::vector<int> choice;
};

class ReplayBuffer {
 public:
  ReplayBuffer(int state_dim, int action_dim, std::size_t capacity);

  void add(const Vector& state, const Vector& action, const Vector& next_state, float reward,
           bool done, int choice = 0);
  // Uniform indices with replacement, as the reference implementation samples.
  void sample(int batch_size, Rng& rng, TransitionBatch& batch) const;

  std::size_t size() const { return size_; }
  std::size_t capacity() const { return capacity_; }
  int state_dim() const { return state_dim_; }
  int action_dim() const { return action_dim_; }
  // Bytes held by the storage (all of it is allocated up front).
  std::size_t memory_bytes() const;

 private:
  int state_dim_;
  int action_dim_;
  std::size_t capacity_;
  std::size_t size_ = 0;
  std::size_t next_ = 0;
  std::vector<float> state_;
  std::vector<float> action_;
  std::vector<float> next_state_;
  std::vector<float> reward_;
  std::vector<float> not_done_;
  std::vector<std::int32_t> choice_;
};

}  // namespace tla
