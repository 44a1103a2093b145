// How every node of the graph resolves its configuration: the ROS parameters config_file and
// config_overrides of the graph's namespace, resolved and validated by tla::resolve_config
// (the same resolution as tla_train), plus the env's dimensions.
#pragma once

#include <ros/ros.h>

#include <boost/make_shared.hpp>
#include <cstdio>
#include <utility>
#include <string>

#include "tla_core/common/process.h"
#include "tla_core/nn/mlp.h"
#include "tla_core/run/train_config.h"

namespace tla_ros {

struct NodeConfig {
  tla::TrainConfig train;
  int state_dim = 0;
  int action_dim = 0;
  std::string run_dir;
};

// The group's config: from its parameters (config_file, env, algo, seed, steps,
// config_overrides, mode and the asynchronous mode's keys), or, with config_from (join.launch),
// the learner's resolved config in that parameter, for group actor_group. Throws
// tla::InvalidInput naming the bad parameter.
NodeConfig load_node_config(const ros::NodeHandle& nh);
// The config from the group's parameters alone.
tla::TrainConfig resolved_config(const ros::NodeHandle& nh);

// Networks with the shapes the learner publishes (for shape checks and MAC counts).
tla::Mlp actor_shape(const NodeConfig& config);
tla::Mlp gate_shape(const NodeConfig& config);

// Tells the sim that a node's subscriptions are in place: its name (the last part of its private
// namespace, e.g. "switch"), latched on <ns>/ready. The sim starts the run once every name of its
// ready_nodes parameter has been announced. (Counting subscribers cannot tell: all nodes of one
// nodelet manager share one connection per topic.)
class ReadyAnnouncement {
 public:
  ReadyAnnouncement() = default;
  ReadyAnnouncement(ros::NodeHandle& nh, const ros::NodeHandle& private_nh);

 private:
  ros::Publisher publisher_;
};

// Publishes through a shared pointer: a subscriber in the same nodelet manager receives this
// very message, without serialisation.
template <typename Msg>
void publish_shared(const ros::Publisher& publisher, Msg message) {
  publisher.publish(boost::make_shared<Msg>(std::move(message)));
}

// Runs a node's main: builds the node, reports a configuration error as FATAL and exits 1.
template <typename Node>
int run_node(int argc, char** argv, const char* name) {
  tla::configure_process();
  // Line-buffered, so progress reaches a log file as it happens when roslaunch output goes to one.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  ros::init(argc, argv, name);
  ros::NodeHandle nh;
  ros::NodeHandle private_nh("~");
  try {
    Node node(nh, private_nh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("%s: %s", name, e.what());
    return 1;
  }
  return 0;
}

}  // namespace tla_ros
