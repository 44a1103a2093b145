// slow_policy: acts only at window starts (step % slow_period == 0) on /tla/observation and
// publishes /tla/slow/action. In sync mode it waits for the slow weights the observation asks for.
#include <tla_msgs/Action.h>
#include <tla_msgs/Observation.h>

#include <optional>

#include "tla_core/agents/actor_policy.h"
#include "tla_core/run/components.h"
#include "tla_core/tla/switch.h"
#include "tla_ros/conversions.h"
#include "tla_ros/node_config.h"
#include "tla_ros/queues.h"
#include "tla_ros/weights_cache.h"

namespace tla_ros {

class SlowPolicyNode {
 public:
  SlowPolicyNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh)
      : config_(load_node_config(nh)),
        policy_(tla::make_policy(config_.train, tla::streams::kSlowPolicy)),
        weights_(nh, "weights/slow", actor_shape(config_), [this] { try_act(); }) {
    publisher_ = nh.advertise<tla_msgs::Action>("slow/action", kPerStepQueue);
    subscriber_ = nh.subscribe("observation", 1000, &SlowPolicyNode::on_observation, this,
                               ros::TransportHints().tcpNoDelay());
    ready_ = ReadyAnnouncement(nh, private_nh);
    ROS_INFO("slow_policy: %s, acts every %d steps", config_.train.env.c_str(), config_.train.slow_period);
  }

 private:
  void on_observation(const tla_msgs::Observation::ConstPtr& msg) {
    // Without a slow layer (TD3) the node stays in the graph but never acts.
    if (!layers_.slow) return;
    if (!msg->act || !tla::is_window_start(static_cast<int>(msg->step), config_.train.slow_period)) return;
    std::optional<tla::Observation> obs = accepted_observation(*msg, config_.state_dim, "slow_policy");
    if (!obs) return;
    pending_ = std::move(obs);
    try_act();
  }

  void try_act() {
    if (!pending_) return;
    const tla::Observation& obs = *pending_;
    if (obs.mode != tla::ActMode::kWarmup && !weights_.ready_for(obs.weights_version)) return;
    tla::ExecutedAction out;
    out.episode = obs.episode;
    out.step = obs.step;
    out.action = policy_->act(weights_.network(), obs);
    publish_shared(publisher_, to_msg(out, weights_.version()));
    pending_.reset();
  }

  NodeConfig config_;
  tla::Layers layers_ = tla::layers_of(tla::algorithm_from_string(config_.train.algo));
  std::unique_ptr<tla::Policy> policy_;
  WeightsCache weights_;
  std::optional<tla::Observation> pending_;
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
