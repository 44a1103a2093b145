#include "tla_ros/weights_cache.h"

#include "tla_ros/conversions.h"

namespace tla_ros {

WeightsCache::WeightsCache(ros::NodeHandle& nh, const std::string& topic, tla::Mlp shape,
                           std::function<void()> on_update)
    : network_(std::move(shape)), on_update_(std::move(on_update)) {
  subscriber_ = nh.subscribe(topic, 10, &WeightsCache::on_weights, this, ros::TransportHints().tcpNoDelay());
}

const tla::Mlp& WeightsCache::network() {
  if (pending_) {
    // Checked on arrival already; load_weights checks again (20 us), only for weights in use.
    load_weights(*pending_, network_);
    pending_.reset();
  }
  return network_;
}

void WeightsCache::on_weights(const tla_msgs::PolicyWeights::ConstPtr& msg) {
  if (received_ && msg->version < version_) return;  // older than what we hold
  try {
    check_weights(*msg, network_);
  } catch (const std::exception& e) {
    ROS_ERROR("rejected weights for '%s' version %lu: %s; keeping version %lu", msg->agent.c_str(),
              static_cast<unsigned long>(msg->version), e.what(), static_cast<unsigned long>(version_));
    return;
  }
  pending_ = msg;
  received_ = true;
  version_ = msg->version;
  valid_through_ = current_through(*msg);
  if (on_update_) on_update_();
}

}  // namespace tla_ros
