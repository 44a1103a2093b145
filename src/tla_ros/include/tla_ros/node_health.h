// What every node of the graph reports of its inputs, on <group>/node_status once a second
// (tla_msgs/NodeStatus): messages refused because their publisher does not own the topic
// (each logged as an ERROR naming the publisher and the owner), rejected for their content,
// ignored as repeats; its waits longer than stall_timeout, and the answers it sent again. The
// watchdog: a node that waits for an input names it here, and when the wait outlasts the group's
// stall_timeout parameter (seconds, default 5) the node logs a WARN naming what it waits for
// and from whom, and runs its recovery (the sim sends its observation again).
#pragma once

#include <ros/ros.h>

#include <cstdint>
#include <functional>
#include <string>

#include "tla_ros/topic_owners.h"

namespace tla_ros {

class NodeHealth {
 public:
  // node: the name the node logs under ("switch"). Advertises node_status. Throws
  // tla::InvalidInput for a bad stall_timeout or publishers parameter.
  NodeHealth(ros::NodeHandle& group, std::string node);
  // Its timer calls back into it: it stays where it was made.
  NodeHealth(const NodeHealth&) = delete;
  NodeHealth& operator=(const NodeHealth&) = delete;

  // Whether a message comes from the owner of its topic; if not, logs an ERROR naming the
  // publisher (at most one a second per topic) and counts it.
  template <typename Message>
  bool from_owner(const ros::MessageEvent<const Message>& event, Owner owner, const char* topic) {
    return from_owner(event.getPublisherName(), owner, topic);
  }
  bool from_owner(const std::string& publisher, Owner owner, const char* topic);
  void count_malformed() { ++status_.malformed; }
  void count_duplicate() { ++status_.duplicates; }
  void count_resent() { ++status_.resent; }
  void set_generation(std::uint32_t generation) { status_.generation = generation; }
  const TopicOwners& owners() const { return owners_; }

  // The node now waits for `what` from `owner` (replacing any earlier wait): after stall_timeout
  // it logs a WARN and calls on_stall, then again after each further stall_timeout.
  void wait_for(std::string what, Owner owner, std::function<void()> on_stall = nullptr);
  void stop_waiting() { waiting_ = false; }
  double stall_timeout() const { return stall_timeout_; }

 private:
  void on_timer(const ros::WallTimerEvent&);

  std::string node_;
  TopicOwners owners_;
  double stall_timeout_ = 5.0;
  struct Counts {
    std::uint32_t generation = 0;
    std::uint64_t foreign = 0, malformed = 0, duplicates = 0, stalls = 0, resent = 0;
  } status_;
  bool waiting_ = false;
  std::string waiting_for_;
  Owner waiting_on_ = Owner::kSim;
  std::function<void()> on_stall_;
  ros::WallTime wait_since_;
  ros::WallTime last_status_;
  std::vector<ros::WallTime> last_foreign_log_;  // per topic index, for the throttle
  std::vector<std::string> foreign_topics_;
  ros::Publisher status_pub_;
  ros::WallTimer timer_;
};

}  // namespace tla_ros
