// fast_policy: computes an action only for steps whose /tla/gate says the fast layer is open,
// from the matching /tla/observation, and publishes /tla/fast/action.
#include <tla_msgs/Action.h>
#include <tla_msgs/GateState.h>
#include <tla_msgs/Observation.h>

#include <map>
#include <utility>

#include "tla_core/agents/actor_policy.h"
#include "tla_core/run/trainer.h"
#include "tla_ros/conversions.h"
#include "tla_ros/node_config.h"
#include "tla_ros/weights_cache.h"

namespace tla_ros {

class FastPolicyNode {
 public:
  explicit FastPolicyNode(ros::NodeHandle& nh)
      : config_(load_node_config(nh)),
        policy_(config_.action_dim, config_.max_action, static_cast<float>(config_.train.exploration_noise),
                tla::Rng(config_.train.seed, tla::streams::kFastPolicy)),
        weights_(nh, "weights/fast", actor_shape(config_), [this] { try_act(); }) {
    publisher_ = nh.advertise<tla_msgs::Action>("fast/action", 100);
    observations_ = nh.subscribe("observation", 1000, &FastPolicyNode::on_observation, this,
                                 ros::TransportHints().tcpNoDelay());
    gates_ = nh.subscribe("gate", 1000, &FastPolicyNode::on_gate, this, ros::TransportHints().tcpNoDelay());
    ROS_INFO("fast_policy: %s, acts while the gate is open", config_.train.env.c_str());
  }

 private:
  using Key = std::pair<std::uint64_t, std::uint32_t>;  // (episode, step)
  static constexpr std::size_t kMaxPending = 64;

  void on_observation(const tla_msgs::Observation::ConstPtr& msg) {
    if (!msg->act) return;
    try {
      observations_by_key_[{msg->episode, msg->step}] = from_msg(*msg, config_.state_dim);
    } catch (const std::exception& e) {
      ROS_ERROR("fast_policy: rejected observation (episode %lu step %u): %s", static_cast<unsigned long>(msg->episode),
                msg->step, e.what());
      return;
    }
    trim(observations_by_key_);
    try_act();
  }

  void on_gate(const tla_msgs::GateState::ConstPtr& msg) {
    if (!msg->fast_active) return;
    open_gates_[{msg->episode, msg->step}] = true;
    trim(open_gates_);
    try_act();
  }

  template <typename Map>
  static void trim(Map& map) {
    while (map.size() > kMaxPending) map.erase(map.begin());
  }

  void try_act() {
    for (auto gate = open_gates_.begin(); gate != open_gates_.end();) {
      const auto obs = observations_by_key_.find(gate->first);
      if (obs == observations_by_key_.end()) {
        ++gate;
        continue;
      }
      if (obs->second.mode != tla::ActMode::kWarmup && !weights_.ready_for(obs->second.weights_version)) return;
      tla::ExecutedAction out;
      out.episode = obs->second.episode;
      out.step = obs->second.step;
      out.fast = true;
      out.action = policy_.act(weights_.network(), obs->second.state, obs->second.mode);
      publisher_.publish(to_msg(out, weights_.version()));
      observations_by_key_.erase(obs);
      gate = open_gates_.erase(gate);
    }
    // Observations whose gate stayed closed are never acted on; keep only recent ones.
  }

  NodeConfig config_;
  tla::ActorPolicy policy_;
  WeightsCache weights_;
  std::map<Key, tla::Observation> observations_by_key_;
  std::map<Key, bool> open_gates_;
  ros::Publisher publisher_;
  ros::Subscriber observations_;
  ros::Subscriber gates_;
};

}  // namespace tla_ros

int main(int argc, char** argv) { return tla_ros::run_node<tla_ros::FastPolicyNode>(argc, argv, "fast_policy"); }
