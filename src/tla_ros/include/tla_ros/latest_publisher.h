// A publisher that hands every new subscriber the latest message, as a latched one does. roscpp's
// own latch serialises each message it publishes, to keep a copy for later subscribers, even when
// every subscriber shares the process and takes the message by pointer: for the learner's three
// networks, 1.5 MB copied after every update. This one keeps the pointer and serialises only for
// a subscriber that connects.
#pragma once

#include <ros/ros.h>

#include <boost/make_shared.hpp>
#include <boost/shared_ptr.hpp>
#include <cstdint>
#include <string>

namespace tla_ros {

template <typename Msg>
class LatestPublisher {
 public:
  LatestPublisher() = default;
  // The connect callback refers to this object: it stays where it is.
  LatestPublisher(const LatestPublisher&) = delete;
  LatestPublisher& operator=(const LatestPublisher&) = delete;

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
  ros::Publisher publisher_;
  boost::shared_ptr<Msg> latest_;
};

}  // namespace tla_ros
