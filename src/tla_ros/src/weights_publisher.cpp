#include "tla_ros/weights_publisher.h"

#include <vector>

#include "tla_ros/conversions.h"
#include "tla_ros/queues.h"

namespace tla_ros {

WeightsPublisher::WeightsPublisher(ros::NodeHandle& nh, std::uint32_t generation) : generation_(generation) {
  slow_.advertise(nh, "weights/slow", kWeightsQueue);
  fast_.advertise(nh, "weights/fast", kWeightsQueue);
  gate_.advertise(nh, "weights/gate", kWeightsQueue);
}

void WeightsPublisher::publish(const Networks& networks, const tla::NetworkUse& wanted, bool all) {
  struct Due {
    const tla::Mlp& network;
    const char* agent;
    std::uint64_t through;
    std::uint64_t& sent_through;
    LatestPublisher<tla_msgs::PolicyWeights>& publisher;
    tla_msgs::PolicyWeights msg;
  };
  std::vector<Due> due;
  const auto add = [&](bool want, const tla::Mlp& network, const char* agent, std::uint64_t through,
                       std::uint64_t& sent, LatestPublisher<tla_msgs::PolicyWeights>& publisher) {
    if (all || (want && sent < networks.version)) due.push_back(Due{network, agent, through, sent, publisher, {}});
  };
  add(wanted.slow, networks.slow, "slow", networks.through.slow, sent_through_.slow, slow_);
  add(wanted.fast, networks.fast, "fast", networks.through.fast, sent_through_.fast, fast_);
  add(wanted.gate, networks.gate, "gate", networks.through.gate, sent_through_.gate, gate_);
  // Copying a network into its message is bound by writing to memory that is not in cache
  // (Pendulum's actor is 480 KB): with two or more due, the copier writes one.
  const auto copy = [this, &networks](Due& d) {
    d.msg = to_msg(d.network, d.agent, networks.version, d.through);
    d.msg.generation = generation_;
  };
  if (due.size() > 1) {
    copier_.run_beside([&] { copy(due.back()); }, [&] {
      for (std::size_t i = 0; i + 1 < due.size(); ++i) copy(due[i]);
    });
  } else {
    for (Due& d : due) copy(d);
  }
  for (Due& d : due) {
    d.publisher.publish(std::move(d.msg));
    d.sent_through = d.through;
  }
}

}  // namespace tla_ros
