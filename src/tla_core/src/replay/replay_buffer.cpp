#include "tla_core/replay/replay_buffer.h"

#include <algorithm>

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

}  // namespace tla
