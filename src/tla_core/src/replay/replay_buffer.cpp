#include "tla_core/replay/replay_buffer.h"

#include <algorithm>

#include "tla_core/common/archive.h"
#include "tla_core/common/error.h"

namespace tla {

ReplayBuffer::ReplayBuffer(int state_dim, int action_dim, std::size_t capacity)
    : state_dim_(state_dim), action_dim_(action_dim), capacity_(capacity) {
  if (capacity == 0) throw InvalidInput("replay_capacity: expected >= 1, got 0");
  state_.resize(capacity * state_dim);
  action_.resize(capacity * action_dim);
  next_state_.resize(capacity * state_dim);
  reward_.resize(capacity);
  not_done_.resize(capacity);
  choice_.resize(capacity);
}

void ReplayBuffer::add(const Vector& state, const Vector& action, const Vector& next_state,
                       float reward, bool done, int choice) {
  std::copy(state.data(), state.data() + state_dim_, state_.begin() + next_ * state_dim_);
  std::copy(action.data(), action.data() + action_dim_, action_.begin() + next_ * action_dim_);
  std::copy(next_state.data(), next_state.data() + state_dim_,
            next_state_.begin() + next_ * state_dim_);
  reward_[next_] = reward;
  not_done_[next_] = done ? 0.0f : 1.0f;
  choice_[next_] = choice;
  next_ = (next_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
  ++added_;
}

void ReplayBuffer::sample(int batch_size, Rng& rng, TransitionBatch& batch) const {
  if (size_ == 0) throw InvalidInput("replay: cannot sample from an empty buffer");
  batch.state.resize(state_dim_, batch_size);
  batch.action.resize(action_dim_, batch_size);
  batch.next_state.resize(state_dim_, batch_size);
  batch.reward.resize(1, batch_size);
  batch.not_done.resize(1, batch_size);
  batch.choice.resize(batch_size);
  for (int b = 0; b < batch_size; ++b) {
    const std::size_t i = rng.uniform_int(size_);
    std::copy_n(state_.begin() + i * state_dim_, state_dim_, batch.state.col(b).data());
    std::copy_n(action_.begin() + i * action_dim_, action_dim_, batch.action.col(b).data());
    std::copy_n(next_state_.begin() + i * state_dim_, state_dim_, batch.next_state.col(b).data());
    batch.reward(0, b) = reward_[i];
    batch.not_done(0, b) = not_done_[i];
    batch.choice[b] = choice_[i];
  }
}

std::size_t ReplayBuffer::memory_bytes() const {
  return (state_.size() + action_.size() + next_state_.size() + reward_.size() + not_done_.size()) *
             sizeof(float) +
         choice_.size() * sizeof(std::int32_t);
}

namespace {

// Each field's values of add indices [first, last) in add order, from (or into) the ring's slots
// (index % capacity), in at most two contiguous runs.
template <typename Visit>
void for_each_run(std::uint64_t first, std::uint64_t last, std::size_t capacity, Visit visit) {
  std::uint64_t index = first;
  while (index < last) {
    const std::size_t slot = static_cast<std::size_t>(index % capacity);
    const std::size_t run = static_cast<std::size_t>(std::min<std::uint64_t>(last - index, capacity - slot));
    visit(slot, run);
    index += run;
  }
}

}  // namespace

void ReplayBuffer::save_entries(std::uint64_t first, std::uint64_t last, ArchiveWriter& out) const {
  const std::uint64_t held_from = added_ > capacity_ ? added_ - capacity_ : 0;
  if (first > last || first < held_from || last > added_) {
    throw InvalidInput("replay: cannot save transitions [" + std::to_string(first) + ", " + std::to_string(last) +
                       "): the buffer holds [" + std::to_string(held_from) + ", " + std::to_string(added_) + ")");
  }
  out.u64(static_cast<std::uint64_t>(state_dim_));
  out.u64(static_cast<std::uint64_t>(action_dim_));
  out.u64(first);
  out.u64(last);
  const auto field = [&](const auto& values, std::size_t width) {
    out.u64((last - first) * width);
    for_each_run(first, last, capacity_, [&](std::size_t slot, std::size_t run) {
      out.raw_bytes(values.data() + slot * width, run * width * sizeof(values[0]));
    });
  };
  field(state_, state_dim_);
  field(action_, action_dim_);
  field(next_state_, state_dim_);
  field(reward_, 1);
  field(not_done_, 1);
  field(choice_, 1);
}

void ReplayBuffer::load_entries(ArchiveReader& in) {
  const std::uint64_t state_dim = in.u64();
  const std::uint64_t action_dim = in.u64();
  if (state_dim != static_cast<std::uint64_t>(state_dim_) || action_dim != static_cast<std::uint64_t>(action_dim_)) {
    in.fail("replay: transitions of state " + std::to_string(state_dim) + " and action " + std::to_string(action_dim) +
            " values, expected " + std::to_string(state_dim_) + " and " + std::to_string(action_dim_));
  }
  const std::uint64_t first = in.u64();
  const std::uint64_t last = in.u64();
  const bool empty = added_ == 0;
  if (last < first || (!empty && first > added_)) {
    in.fail("replay: transitions [" + std::to_string(first) + ", " + std::to_string(last) + ") do not follow the " +
            std::to_string(added_) + " loaded");
  }
  const auto field = [&](auto& values, std::size_t width, const char* name) {
    if (in.u64() != (last - first) * width) in.fail(std::string("replay: wrong number of ") + name + " values");
    for_each_run(first, last, capacity_, [&](std::size_t slot, std::size_t run) {
      in.raw_bytes(values.data() + slot * width, run * width * sizeof(values[0]));
    });
  };
  field(state_, state_dim_, "state");
  field(action_, action_dim_, "action");
  field(next_state_, state_dim_, "next_state");
  field(reward_, 1, "reward");
  field(not_done_, 1, "not_done");
  field(choice_, 1, "choice");
  if (empty) loaded_from_ = first;
  added_ = std::max(added_, last);
  size_ = static_cast<std::size_t>(std::min<std::uint64_t>(added_, capacity_));
  next_ = static_cast<std::size_t>(added_ % capacity_);
}

}  // namespace tla
