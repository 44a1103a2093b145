// fast_policy: computes an action only for steps whose /tla/gate says the fast layer is open,
// from the matching /tla/observation, and publishes /tla/fast/action.
#include <tla_msgs/Action.h>
#include <tla_msgs/GateState.h>
#include <tla_msgs/Observation.h>

#include <optional>
#include <utility>

#include "tla_core/agents/actor_policy.h"
#include "tla_core/run/components.h"
#include "tla_ros/conversions.h"
#include "tla_ros/node_config.h"
#include "tla_ros/pending_by_step.h"
#include "tla_ros/queues.h"
#include "tla_ros/weights_cache.h"

namespace tla_ros {

class FastPolicyNode {
 public:
  FastPolicyNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh)
      : config_(load_node_config(nh)),
        policy_(tla::make_policy(config_.train, tla::streams::kFastPolicy)),
        weights_(nh, "weights/fast", actor_shape(config_), [this] { try_act(); }) {
    publisher_ = nh.advertise<tla_msgs::Action>("fast/action", kPerStepQueue);
    observation_sub_ = nh.subscribe("observation", 1000, &FastPolicyNode::on_observation, this,
                                 ros::TransportHints().tcpNoDelay());
    gate_sub_ = nh.subscribe("gate", 1000, &FastPolicyNode::on_gate, this, ros::TransportHints().tcpNoDelay());
    ready_ = ReadyAnnouncement(nh, private_nh);
    ROS_INFO("fast_policy: %s, acts while the gate is open", config_.train.env.c_str());
  }

 private:
  void on_observation(const tla_msgs::Observation::ConstPtr& msg) {
    if (!msg->act) return;
    std::optional<tla::Observation> obs = accepted_observation(*msg, config_.state_dim, "fast_policy");
    if (!obs) return;
    observations_.put({msg->episode, msg->step}, std::move(*obs));
    try_act();
  }

  void on_gate(const tla_msgs::GateState::ConstPtr& msg) {
    if (!msg->fast_active) return;
    last_gate_ = StepKey{msg->episode, msg->step};
    try_act();
  }

  // Acts on the newest open gate whose observation has arrived. In sync mode only one step is
  // ever outstanding, so older unmatched entries are steps whose gate stayed closed.
  void try_act() {
    if (!last_gate_) return;
    const tla::Observation* obs = observations_.find(*last_gate_);
    if (obs == nullptr) return;
    if (obs->mode != tla::ActMode::kWarmup && !weights_.ready_for(obs->weights_version)) return;
    tla::ExecutedAction out;
    out.episode = obs->episode;
    out.step = obs->step;
    out.fast = true;
    out.action = policy_->act(weights_.network(), *obs);
    publish_shared(publisher_, to_msg(out, weights_.version()));
    observations_.erase(*last_gate_);
    last_gate_.reset();
  }

  NodeConfig config_;
  std::unique_ptr<tla::Policy> policy_;
  WeightsCache weights_;
  PendingByStep<tla::Observation> observations_;
  std::optional<StepKey> last_gate_;
  ros::Publisher publisher_;
  ReadyAnnouncement ready_;
  ros::Subscriber observation_sub_;
  ros::Subscriber gate_sub_;
};

}  // namespace tla_ros

#ifdef TLA_NODELET
#include "tla_ros/nodelet.h"
TLA_ROS_EXPORT_NODELET(FastPolicyNode)
#else
int main(int argc, char** argv) { return tla_ros::run_node<tla_ros::FastPolicyNode>(argc, argv, "fast_policy"); }
#endif
