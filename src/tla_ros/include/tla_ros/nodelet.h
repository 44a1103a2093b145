// Every node of the graph also as a nodelet: the same node class, built on the nodelet's public
// and private node handles, so one manager can hold the whole graph and pass messages between
// the nodes as shared pointers, without serialisation.
#pragma once

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/callback_queue.h>
#include <ros/spinner.h>

#include <memory>

#include "tla_core/common/process.h"

namespace tla_ros {

// The node's callbacks go to a queue of its own, served by one thread once the node is built:
// as in a node process, where nothing is called back before ros::spin(), no callback runs on a
// half-built node (the manager's threads would otherwise deliver latched weights at once), and
// a node's callbacks still run one at a time.
template <typename Node>
class NodeNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    tla::configure_process();
    ros::NodeHandle nh = getNodeHandle();
    ros::NodeHandle private_nh = getPrivateNodeHandle();
    nh.setCallbackQueue(&queue_);
    private_nh.setCallbackQueue(&queue_);
    try {
      node_ = std::make_unique<Node>(nh, private_nh);
    } catch (const std::exception& e) {
      // As the node processes exit 1 on a bad configuration, the manager (required) ends the launch.
      NODELET_FATAL("%s: %s", getName().c_str(), e.what());
      ros::shutdown();
      return;
    }
    spinner_ = std::make_unique<ros::AsyncSpinner>(1, &queue_);
    spinner_->start();
  }

  // Declared in this order so that the spinner stops before the node goes, and the node before
  // its queue.
  ros::CallbackQueue queue_;
  std::unique_ptr<Node> node_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
};

}  // namespace tla_ros

// Registers tla_ros/<Node>let (e.g. SimNode -> tla_ros/SimNodelet) with pluginlib.
#define TLA_ROS_EXPORT_NODELET(Node)                                      \
  namespace tla_ros {                                                     \
  class Node##let final : public NodeNodelet<Node> {};                    \
  }                                                                       \
  PLUGINLIB_EXPORT_CLASS(tla_ros::Node##let, nodelet::Nodelet)
