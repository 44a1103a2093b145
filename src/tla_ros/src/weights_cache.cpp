#include "tla_ros/weights_cache.h"

#include "tla_ros/conversions.h"
#include "tla_ros/queues.h"

namespace tla_ros {

WeightsCache::WeightsCache(ros::NodeHandle& nh, const std::string& topic, tla::Mlp shape, NodeHealth& health,
                           std::function<void()> on_update)
    : network_(std::move(shape)), topic_(topic), health_(health), on_update_(std::move(on_update)) {
  subscriber_ = nh.subscribe(topic, kWeightsSubscriberQueue, &WeightsCache::on_weights, this, ros::TransportHints().tcpNoDelay());
}

const tla::Mlp& WeightsCache::network() {
  if (pending_) {
    // Checked on arrival already; load_weights checks again (20 us), only for weights in use.
    load_weights(*pending_, network_);
    pending_.reset();
  }
  return network_;
}

void WeightsCache::on_weights(const ros::MessageEvent<const tla_msgs::PolicyWeights>& event) {
  if (!health_.from_owner(event, Owner::kLearner, topic_.c_str())) return;
  const tla_msgs::PolicyWeights::ConstPtr msg = event.getMessage();
  // Older than what we hold: of an earlier generation, or an earlier version of this one. A newer
  // generation replaces any version (the learner went back to a checkpoint).
  if (!held_.replaced_by(msg->generation, msg->version)) {
    health_.count_duplicate();
    return;
  }
  try {
    check_weights(*msg, network_);
  } catch (const std::exception& e) {
    health_.count_malformed();
    ROS_ERROR("rejected weights for '%s' version %lu: %s; keeping version %lu", msg->agent.c_str(),
              static_cast<unsigned long>(msg->version), e.what(), static_cast<unsigned long>(held_.version));
    return;
  }
  pending_ = msg;
  held_.hold(msg->generation, msg->version, msg->valid_through);
  if (on_update_) on_update_();
}

}  // namespace tla_ros
