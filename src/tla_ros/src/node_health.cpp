#include "tla_ros/node_health.h"

#include <tla_msgs/NodeStatus.h>

#include <algorithm>

#include "tla_core/common/error.h"
#include "tla_ros/queues.h"

namespace tla_ros {

NodeHealth::NodeHealth(ros::NodeHandle& group, std::string node) : node_(std::move(node)), owners_(group) {
  group.param("stall_timeout", stall_timeout_, 5.0);
  if (!(stall_timeout_ > 0.0)) {
    throw tla::InvalidInput(group.resolveName("stall_timeout") + ": expected seconds > 0, got " +
                            std::to_string(stall_timeout_));
  }
  status_pub_ = group.advertise<tla_msgs::NodeStatus>("node_status", kControlQueue);
  last_status_ = ros::WallTime::now();
  timer_ = group.createWallTimer(ros::WallDuration(0.25), &NodeHealth::on_timer, this);
}

bool NodeHealth::from_owner(const std::string& publisher, Owner owner, const char* topic) {
  if (owners_.owns(owner, publisher)) return true;
  ++status_.foreign;
  const auto found = std::find(foreign_topics_.begin(), foreign_topics_.end(), topic);
  const std::size_t index = static_cast<std::size_t>(found - foreign_topics_.begin());
  if (found == foreign_topics_.end()) {
    foreign_topics_.push_back(topic);
    last_foreign_log_.emplace_back();
  }
  const ros::WallTime now = ros::WallTime::now();
  if ((now - last_foreign_log_[index]).toSec() >= 1.0) {
    last_foreign_log_[index] = now;
    ROS_ERROR("%s: ignored a message on %s from %s: only %s publishes there (%lu foreign messages so far)",
              node_.c_str(), topic, publisher.c_str(), owners_.describe(owner).c_str(),
              static_cast<unsigned long>(status_.foreign));
  }
  return false;
}

void NodeHealth::wait_for(std::string what, Owner owner, std::function<void()> on_stall) {
  waiting_ = true;
  waiting_for_ = std::move(what);
  waiting_on_ = owner;
  on_stall_ = std::move(on_stall);
  wait_since_ = ros::WallTime::now();
}

void NodeHealth::on_timer(const ros::WallTimerEvent&) {
  const ros::WallTime now = ros::WallTime::now();
  if (waiting_ && (now - wait_since_).toSec() > stall_timeout_) {
    ++status_.stalls;
    ROS_WARN("%s: waited %.1f s for %s from %s%s", node_.c_str(), (now - wait_since_).toSec(), waiting_for_.c_str(),
             owners_.describe(waiting_on_).c_str(), on_stall_ ? "; asking again" : "");
    wait_since_ = now;
    if (on_stall_) on_stall_();
  }
  if ((now - last_status_).toSec() >= 1.0) {
    last_status_ = now;
    tla_msgs::NodeStatus status;
    status.node = node_;
    status.generation = status_.generation;
    status.foreign = status_.foreign;
    status.malformed = status_.malformed;
    status.duplicates = status_.duplicates;
    status.stalls = status_.stalls;
    status.resent = status_.resent;
    status_pub_.publish(status);
  }
}

}  // namespace tla_ros
