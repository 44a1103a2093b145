// A publisher that hands each subscriber the latest message when it connects, as a latched one
// does. roscpp's own latch serialises each message it publishes, to keep a copy for later
// subscribers, even when every subscriber shares the process and takes the message by pointer:
// for the learner's networks, up to 1.5 MB copied after each update. This one keeps the pointer
// and serialises only for a subscriber that connects.
//
// Limits against a real latch: roscpp makes one connection per topic and process, so a second
// subscriber in a process already subscribed gets nothing until the next message (in the graph
// each weights topic has one subscriber per process). A subscriber in another process that joins
// mid-run may get the latest message after a newer one still queued for it; the policies drop
// older versions.
#pragma once

#include <ros/ros.h>

#include <boost/make_shared.hpp>
#include <boost/shared_ptr.hpp>
#include <cstdint>
#include <string>
#include <utility>

namespace tla_ros {

template <typename Msg>
class LatestPublisher {
 public:
  LatestPublisher() = default;
  // The connect callback refers to this object: it stays where it is.
  LatestPublisher(const LatestPublisher&) = delete;
  LatestPublisher& operator=(const LatestPublisher&) = delete;
  // Waits for a connect callback that is running, before the message it reads goes.
  ~LatestPublisher() { publisher_.shutdown(); }

  // The connect callbacks run on nh's callback queue, as do the node's other callbacks, which
  // publish: the latest message needs no lock.
  void advertise(ros::NodeHandle& nh, const std::string& topic, std::uint32_t queue_size) {
    publisher_ = nh.advertise<Msg>(topic, queue_size, [this](const ros::SingleSubscriberPublisher& subscriber) {
      if (latest_) subscriber.publish(*latest_);
    });
  }

  void publish(Msg message) {
    latest_ = boost::make_shared<Msg>(std::move(message));
    publisher_.publish(latest_);
  }

 private:
  boost::shared_ptr<Msg> latest_;  // declared first, so it outlives the publisher
  ros::Publisher publisher_;
};

}  // namespace tla_ros
