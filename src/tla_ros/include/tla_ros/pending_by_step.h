// Messages waiting for their partner (an action for its observation, a gate for its
// observation), keyed by (episode, step) and bounded by *arrival* order. Episode ids are not
// ordered in time (evaluation episodes interleave with a training episode), so the store drops
// the entry that arrived first, never the smallest key.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <utility>

namespace tla_ros {

using StepKey = std::pair<std::uint64_t, std::uint32_t>;  // (episode, step)

template <typename Value>
class PendingByStep {
 public:
  explicit PendingByStep(std::size_t capacity = 64) : capacity_(capacity) {}

  // Stores (or replaces) the value for key; drops the oldest arrivals beyond capacity.
  void put(const StepKey& key, Value value) {
    erase(key);
    entries_.emplace_back(key, std::move(value));
    while (entries_.size() > capacity_) entries_.pop_front();
  }

  const Value* find(const StepKey& key) const {
    for (const auto& entry : entries_) {
      if (entry.first == key) return &entry.second;
    }
    return nullptr;
  }

  void erase(const StepKey& key) {
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
      if (it->first == key) {
        entries_.erase(it);
        return;
      }
    }
  }

  std::size_t size() const { return entries_.size(); }

 private:
  std::size_t capacity_;
  std::deque<std::pair<StepKey, Value>> entries_;
};

}  // namespace tla_ros
