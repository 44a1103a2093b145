#include "tla_ros/nodelet.h"

#include <algorithm>

namespace tla_ros {

GraphExecutor& GraphExecutor::shared() {
  static GraphExecutor* const executor = new GraphExecutor();  // deliberately never deleted (see the header)
  return *executor;
}

GraphExecutor::GraphExecutor() : spinner_(1, &queue_) { spinner_.start(); }

void GatedQueue::addCallback(const ros::CallbackInterfacePtr& callback, uint64_t owner_id) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (open_) {
    target_.addCallback(callback, owner_id);
  } else {
    held_.emplace_back(callback, owner_id);
  }
}

void GatedQueue::removeByID(uint64_t owner_id) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    held_.erase(std::remove_if(held_.begin(), held_.end(), [owner_id](const auto& held) { return held.second == owner_id; }),
                held_.end());
  }
  target_.removeByID(owner_id);
}

void GatedQueue::open() {
  const std::lock_guard<std::mutex> lock(mutex_);
  open_ = true;
  for (const auto& [callback, owner_id] : held_) target_.addCallback(callback, owner_id);
  held_.clear();
}

}  // namespace tla_ros
