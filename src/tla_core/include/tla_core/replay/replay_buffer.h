// Fixed-capacity ring buffer of transitions in float32, sampled uniformly with replacement.
// One buffer serves TD3 (state, action, next state, reward, not_done) and the gate, which also
// stores its discrete choice.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tla_core/common/rng.h"
#include "tla_core/common/types.h"

namespace tla {

class ArchiveReader;
class ArchiveWriter;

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

  // Transitions added since the buffer was made; the ring holds the last capacity() of them.
  std::uint64_t added() const { return added_; }
  // Writes the transitions of add indices [first, last), which the ring must still hold.
  // Throws InvalidInput otherwise.
  void save_entries(std::uint64_t first, std::uint64_t last, ArchiveWriter& out) const;
  // Puts transitions save_entries wrote back into the slots they had. Calls must come in add
  // order with no gap; the first call on an empty buffer may start at any index.
  void load_entries(ArchiveReader& in);
  // Whether every transition the ring holds after the loads was loaded.
  bool loaded_completely() const { return added_ - loaded_from_ >= size_; }

 private:
  int state_dim_;
  int action_dim_;
  std::size_t capacity_;
  std::size_t size_ = 0;
  std::size_t next_ = 0;
  std::uint64_t added_ = 0;
  std::uint64_t loaded_from_ = 0;  // the first add index load_entries put back
  std::vector<float> state_;
  std::vector<float> action_;
  std::vector<float> next_state_;
  std::vector<float> reward_;
  std::vector<float> not_done_;
  std::vector<std::int32_t> choice_;
};

// A learner's replay buffer, by the name its checkpoint segments carry.
struct NamedBuffer {
  std::string name;
  ReplayBuffer* buffer;
};

}  // namespace tla
