// The learner's side of /tla/weights/{slow,fast,gate}: sends each network stamped with the
// version through which it stays current, only once its last message has run out (or every
// one, when asked to), and hands each new subscriber the latest (tla_ros/latest_publisher.h).
#pragma once

#include <ros/ros.h>
#include <tla_msgs/PolicyWeights.h>

#include <cstdint>

#include "tla_core/common/worker_thread.h"
#include "tla_core/nn/mlp.h"
#include "tla_core/sync/handshake.h"
#include "tla_core/tla/network_use.h"
#include "tla_ros/latest_publisher.h"

namespace tla_ros {

class WeightsPublisher {
 public:
  // generation: stamped on every message (the run's, in this learner process).
  WeightsPublisher(ros::NodeHandle& nh, std::uint32_t generation);

  struct Networks {
    const tla::Mlp& slow;
    const tla::Mlp& fast;
    const tla::Mlp& gate;
    std::uint64_t version;
    tla::ValidThrough through;
  };
  // Sends each wanted network whose last message stays current only through a version below
  // networks.version; with `all`, every network.
  void publish(const Networks& networks, const tla::NetworkUse& wanted, bool all);

 private:
  std::uint32_t generation_;
  LatestPublisher<tla_msgs::PolicyWeights> slow_, fast_, gate_;
  tla::ValidThrough sent_through_;  // each network's last message stays current through these
  tla::WorkerThread copier_;        // copies one network into its message while this thread copies the rest
};

}  // namespace tla_ros
