// fast_policy: computes an action only for steps whose /tla/gate says the fast layer is open,
// from the matching /tla/observation, and publishes /tla/fast/action. A step it has answered
// already (its observation or gate sent again after a stall) gets the same action again.
#include <tla_msgs/Action.h>
#include <tla_msgs/GateState.h>
#include <tla_msgs/Observation.h>

#include <optional>
#include <utility>

#include "tla_core/agents/actor_policy.h"
#include "tla_core/run/components.h"
#include "tla_ros/conversions.h"
#include "tla_ros/generation.h"
#include "tla_ros/node_config.h"
#include "tla_ros/node_health.h"
#include "tla_ros/pending_by_step.h"
#include "tla_ros/queues.h"
#include "tla_ros/weights_cache.h"

namespace tla_ros {

class FastPolicyNode {
 public:
  FastPolicyNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh)
      : config_(load_node_config(nh)),
        health_(nh, "fast_policy"),
        policy_(tla::make_policy(config_.train, tla::streams::kFastPolicy)),
        weights_(nh, "weights/fast", actor_shape(config_), health_, [this] { try_act(); }) {
    publisher_ = nh.advertise<tla_msgs::Action>("fast/action", kPerStepQueue);
    observation_sub_ = nh.subscribe("observation", kPerStepSubscriberQueue, &FastPolicyNode::on_observation, this,
                                 ros::TransportHints().tcpNoDelay());
    gate_sub_ = nh.subscribe("gate", kPerStepSubscriberQueue, &FastPolicyNode::on_gate, this, ros::TransportHints().tcpNoDelay());
    ready_ = ReadyAnnouncement(nh, private_nh);
    ROS_INFO("fast_policy: %s, acts while the gate is open", config_.train.env.c_str());
  }

 private:
  void on_observation(const ros::MessageEvent<const tla_msgs::Observation>& event) {
    if (!health_.from_owner(event, Owner::kSim, "observation")) return;
    const tla_msgs::Observation& msg = *event.getMessage();
    if (!msg.act) return;
    const bool current = generation_.admit(msg.generation, health_, [this] {
      // Back at an episode's start it may have been in: its random stream starts over. The gate
      // of the new generation's first step may have come first: it stays.
      policy_ = tla::make_policy(config_.train, tla::streams::kFastPolicy);
      observations_ = PendingByStep<tla::Observation>();
      answered_.reset();
    });
    if (!current) return;
    const StepKey key{msg.episode, msg.step};
    if (answered_ && answered_->first == key) return;  // the gate's repeat gets the answer
    std::optional<tla::Observation> obs = accepted_observation(msg, config_.state_dim, "fast_policy");
    if (!obs) {
      health_.count_malformed();
      return;
    }
    observations_.put(key, std::move(*obs));
    try_act();
  }

  void on_gate(const ros::MessageEvent<const tla_msgs::GateState>& event) {
    if (!health_.from_owner(event, Owner::kSwitch, "gate")) return;
    const tla_msgs::GateState& msg = *event.getMessage();
    if (!msg.fast_active) return;
    const StepKey key{msg.episode, msg.step};
    if (answered_ && answered_->first == key) {
      publish_shared(publisher_, answered_->second);
      health_.count_resent();
      return;
    }
    last_gate_ = key;
    try_act();
  }

  // Acts on the newest open gate whose observation has arrived. In sync mode only one step is
  // ever outstanding, so older unmatched entries are steps whose gate stayed closed.
  void try_act() {
    if (!last_gate_) return;
    const tla::Observation* obs = observations_.find(*last_gate_);
    if (obs == nullptr) return;
    if (obs->mode != tla::ActMode::kWarmup && !weights_.ready_for(generation_.current(), obs->weights_version)) {
      health_.wait_for("fast weights current at version " + std::to_string(obs->weights_version), Owner::kLearner);
      return;
    }
    health_.stop_waiting();
    tla::ExecutedAction out;
    out.episode = obs->episode;
    out.step = obs->step;
    out.fast = true;
    out.action = policy_->act(weights_.network(), *obs);
    const tla_msgs::Action msg = to_msg(out, weights_.version());
    answered_ = std::make_pair(*last_gate_, msg);
    publish_shared(publisher_, msg);
    observations_.erase(*last_gate_);
    last_gate_.reset();
  }

  NodeConfig config_;
  NodeHealth health_;
  std::unique_ptr<tla::Policy> policy_;
  WeightsCache weights_;
  Generation generation_;
  PendingByStep<tla::Observation> observations_;
  std::optional<StepKey> last_gate_;
  std::optional<std::pair<StepKey, tla_msgs::Action>> answered_;  // the last action sent, for a repeat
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
