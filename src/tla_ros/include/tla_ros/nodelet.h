// Every node of the graph also as a nodelet: the same node class, built on the nodelet's public
// and private node handles, so one manager can hold the whole graph and pass messages between
// the nodes as shared pointers, without serialisation, all served by one executor thread.
#pragma once

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <ros/spinner.h>

#include <cstdint>
#include <cstdio>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "tla_core/common/process.h"

namespace tla_ros {

// One thread serves the callbacks of every node of the graph in a manager. In sync mode the graph
// is a chain (observation, actions, gate, action...), so more threads only add a wake-up per hop
// between them; with one, a message published in a callback is handled right after it.
class GraphExecutor {
 public:
  // The process's executor, shared by its nodelets, created by the first. It is never destroyed:
  // the manager unloads its nodelets while the process exits, after roscpp's own statics (which
  // a spinner's stop() locks) may be gone.
  static GraphExecutor& shared();
  ros::CallbackQueue& queue() { return queue_; }

 private:
  GraphExecutor();

  ros::CallbackQueue queue_;
  ros::AsyncSpinner spinner_;
};

// A node's callbacks, held back until the node is built (as in a node process, where nothing is
// called back before ros::spin(): the manager would otherwise deliver latched weights to a
// half-built node), then passed on to the executor's queue.
class GatedQueue final : public ros::CallbackQueueInterface {
 public:
  explicit GatedQueue(ros::CallbackQueue& target) : target_(target) {}
  void addCallback(const ros::CallbackInterfacePtr& callback, uint64_t owner_id) override;
  void removeByID(uint64_t owner_id) override;
  void open();

 private:
  ros::CallbackQueue& target_;
  std::mutex mutex_;
  bool open_ = false;
  std::vector<std::pair<ros::CallbackInterfacePtr, uint64_t>> held_;
};

template <typename Node>
class NodeNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    tla::configure_process();
    // Line-buffered, as in the node processes: the manager's output goes to a pipe under roslaunch.
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    queue_ = std::make_unique<GatedQueue>(GraphExecutor::shared().queue());
    ros::NodeHandle nh = getNodeHandle();
    ros::NodeHandle private_nh = getPrivateNodeHandle();
    nh.setCallbackQueue(queue_.get());
    private_nh.setCallbackQueue(queue_.get());
    try {
      node_ = std::make_unique<Node>(nh, private_nh);
    } catch (const std::exception& e) {
      // As the node processes exit 1 on a bad configuration, the manager (required) ends the launch.
      NODELET_FATAL("%s: %s", getName().c_str(), e.what());
      ros::shutdown();
      return;
    }
    queue_->open();
  }

  // Declared in this order so that the node goes first (its subscriptions leave the queue), then
  // its queue.
  std::unique_ptr<GatedQueue> queue_;
  std::unique_ptr<Node> node_;
};

}  // namespace tla_ros

// Registers tla_ros/<Node>let (e.g. SimNode -> tla_ros/SimNodelet) with pluginlib.
#define TLA_ROS_EXPORT_NODELET(Node)                                      \
  namespace tla_ros {                                                     \
  class Node##let final : public NodeNodelet<Node> {};                    \
  }                                                                       \
  PLUGINLIB_EXPORT_CLASS(tla_ros::Node##let, nodelet::Nodelet)
