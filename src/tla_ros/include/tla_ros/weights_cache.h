// The latest weights a policy node received for one agent, with their version and generation;
// sync mode lets a node act only once it holds weights current at the version an observation
// asks for. Only the learner's messages count (tla_ros/topic_owners.h). A deployed controller
// (deploy.launch sets deploy_weights_dir) has no learner: the node loads <agent>.bin from that
// directory once, as version 0 current for every version, and subscribes to nothing.
#pragma once

#include <ros/ros.h>
#include <tla_msgs/PolicyWeights.h>

#include <functional>
#include <string>

#include "tla_core/nn/mlp.h"
#include "tla_core/sync/handshake.h"
#include "tla_ros/node_health.h"

namespace tla_ros {

class WeightsCache {
 public:
  // Subscribes to <topic> (weights/<agent>); on_update runs after each accepted message. With
  // the namespace's deploy_weights_dir set, loads the file instead; throws InvalidInput if it
  // is missing or of another shape.
  WeightsCache(ros::NodeHandle& nh, const std::string& topic, tla::Mlp shape, NodeHealth& health,
               std::function<void()> on_update);
  // The learner sends a network again only once an update may have changed it, so the weights
  // held may be older than `version` and still current for it (PolicyWeights.valid_through).
  // Weights of another generation are current for none of its versions.
  bool ready_for(std::uint32_t generation, std::uint64_t version) const { return held_.ready_for(generation, version); }
  // The latest accepted weights. They are copied into the network here, on the first call after
  // they arrive, not on arrival: a node may hold a newer message before it acts again (a
  // subscriber joining mid-run, or weights published from elsewhere).
  const tla::Mlp& network();
  std::uint64_t version() const { return held_.version; }
  std::uint32_t generation() const { return held_.generation; }

 private:
  void on_weights(const ros::MessageEvent<const tla_msgs::PolicyWeights>& event);
  void load_deployed(const std::string& weights_dir);

  tla::Mlp network_;
  tla_msgs::PolicyWeights::ConstPtr pending_;  // accepted (checked), not yet in network_
  tla::HeldWeights held_;
  std::string topic_;
  NodeHealth& health_;
  std::function<void()> on_update_;
  ros::Subscriber subscriber_;
};

}  // namespace tla_ros
