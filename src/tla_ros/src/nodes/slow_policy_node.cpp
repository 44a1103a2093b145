// slow_policy: acts only at window starts (step % slow_period == 0) on /tla/observation and
// publishes /tla/slow/action. In sync mode it waits for the slow weights the observation asks for.
// An observation it has answered already (the sim sends it again after a stall) gets the same
// action again.
#include <tla_msgs/Action.h>
#include <tla_msgs/Observation.h>

#include <optional>

#include "tla_core/agents/actor_policy.h"
#include "tla_core/run/components.h"
#include "tla_core/tla/switch.h"
#include "tla_ros/conversions.h"
#include "tla_ros/generation.h"
#include "tla_ros/node_config.h"
#include "tla_ros/node_health.h"
#include "tla_ros/pending_by_step.h"
#include "tla_ros/queues.h"
#include "tla_ros/weights_cache.h"

namespace tla_ros {

class SlowPolicyNode {
 public:
  SlowPolicyNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh)
      : config_(load_node_config(nh)),
        health_(nh, "slow_policy"),
        policy_(tla::make_policy(config_.train, tla::streams::kSlowPolicy)),
        weights_(nh, "weights/slow", actor_shape(config_), health_, [this] { try_act(); }) {
    publisher_ = nh.advertise<tla_msgs::Action>("slow/action", kPerStepQueue);
    subscriber_ = nh.subscribe("observation", kPerStepSubscriberQueue, &SlowPolicyNode::on_observation, this,
                               ros::TransportHints().tcpNoDelay());
    ready_ = ReadyAnnouncement(nh, private_nh);
    ROS_INFO("slow_policy: %s, acts every %d steps", config_.train.env.c_str(), config_.train.slow_period);
  }

 private:
  void on_observation(const ros::MessageEvent<const tla_msgs::Observation>& event) {
    if (!health_.from_owner(event, Owner::kSim, "observation")) return;
    const tla_msgs::Observation& msg = *event.getMessage();
    // Without a slow layer (TD3) the node stays in the graph but never acts.
    if (!layers_.slow) return;
    if (!msg.act || !tla::is_window_start(static_cast<int>(msg.step), config_.train.slow_period)) return;
    const bool current = generation_.admit(msg.generation, health_, [this] {
      // Back at an episode's start it may have been in: its random stream starts over.
      policy_ = tla::make_policy(config_.train, tla::streams::kSlowPolicy);
      pending_.reset();
      answered_.reset();
    });
    if (!current) return;
    const StepKey key{msg.episode, msg.step};
    if (answered_ && answered_->first == key) {
      publish_shared(publisher_, answered_->second);
      health_.count_resent();
      return;
    }
    std::optional<tla::Observation> obs = accepted_observation(msg, config_.state_dim, "slow_policy");
    if (!obs) {
      health_.count_malformed();
      return;
    }
    pending_ = std::move(obs);
    try_act();
  }

  void try_act() {
    if (!pending_) return;
    const tla::Observation& obs = *pending_;
    if (obs.mode != tla::ActMode::kWarmup && !weights_.ready_for(generation_.current(), obs.weights_version)) {
      health_.wait_for("slow weights current at version " + std::to_string(obs.weights_version), Owner::kLearner);
      return;
    }
    health_.stop_waiting();
    tla::ExecutedAction out;
    out.episode = obs.episode;
    out.step = obs.step;
    out.action = policy_->act(weights_.network(), obs);
    const tla_msgs::Action msg = to_msg(out, weights_.version());
    answered_ = std::make_pair(StepKey{obs.episode, static_cast<std::uint32_t>(obs.step)}, msg);
    publish_shared(publisher_, msg);
    pending_.reset();
  }

  NodeConfig config_;
  NodeHealth health_;
  tla::Layers layers_ = tla::layers_of(config_.train.algo);
  std::unique_ptr<tla::Policy> policy_;
  WeightsCache weights_;
  Generation generation_;
  std::optional<tla::Observation> pending_;
  std::optional<std::pair<StepKey, tla_msgs::Action>> answered_;  // the last action sent, for a repeat
  ros::Publisher publisher_;
  ReadyAnnouncement ready_;
  ros::Subscriber subscriber_;
};

}  // namespace tla_ros

#ifdef TLA_NODELET
#include "tla_ros/nodelet.h"
TLA_ROS_EXPORT_NODELET(SlowPolicyNode)
#else
int main(int argc, char** argv) { return tla_ros::run_node<tla_ros::SlowPolicyNode>(argc, argv, "slow_policy"); }
#endif
