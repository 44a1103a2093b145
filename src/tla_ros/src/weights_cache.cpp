#include "tla_ros/weights_cache.h"

#include <limits>

#include "tla_core/common/error.h"
#include "tla_core/nn/network_file.h"
#include "tla_ros/conversions.h"
#include "tla_ros/queues.h"

namespace tla_ros {

WeightsCache::WeightsCache(ros::NodeHandle& nh, const std::string& topic, tla::Mlp shape, NodeHealth& health,
                           std::function<void()> on_update)
    : network_(std::move(shape)), topic_(topic), health_(health), on_update_(std::move(on_update)) {
  std::string weights_dir;
  if (nh.getParam("deploy_weights_dir", weights_dir) && !weights_dir.empty()) {
    load_deployed(weights_dir);
    return;
  }
  subscriber_ = nh.subscribe(topic, kWeightsSubscriberQueue, &WeightsCache::on_weights, this, ros::TransportHints().tcpNoDelay());
}

void WeightsCache::load_deployed(const std::string& weights_dir) {
  const std::string agent = topic_.substr(topic_.rfind('/') + 1);
  const std::string path = weights_dir + "/" + agent + ".bin";
  const tla::Mlp saved = tla::load_network(path);
  if (saved.layer_sizes() != network_.layer_sizes()) {
    throw tla::InvalidInput("deploy_weights_dir: " + path + " holds layers " + tla::layer_sizes_text(saved.layer_sizes()) +
                            "; expected " + tla::layer_sizes_text(network_.layer_sizes()) + " for the run's config");
  }
  const std::vector<float> parameters = saved.parameters();
  network_.set_parameters(parameters.data(), parameters.size());
  held_.hold(0, 0, std::numeric_limits<std::uint64_t>::max());
  ROS_INFO("loaded the %s weights from %s", agent.c_str(), path.c_str());
}

const tla::Mlp& WeightsCache::network() {
  if (pending_) {
    // Checked on arrival already; load_weights checks again, only for weights in use.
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
