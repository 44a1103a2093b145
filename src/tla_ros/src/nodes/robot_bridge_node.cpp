// robot_bridge: the deployed controller's link to a robot (deploy.launch), in the sim's place.
// It takes the robot's sensor_msgs/JointState on robot/joint_states (or a
// std_msgs/Float64MultiArray on robot/observation, per the adapter's source), turns it into the
// controller's observation with the observation adapter (~adapter, or ~adapter_dir/<env>.yaml)
// and publishes it on /tla/observation as the next step of one deterministic episode
// (tla_core/deploy/robot_bridge.h). The switch's /tla/action for that step goes out on
// robot/command as a Float64MultiArray, clipped to the env's action limits: the message
// ros_control's forward and effort group controllers take. While no robot observation has come
// for ~observation_timeout it sends ~safe_action (zeros or hold) and warns once. The
// robot/enable service (std_srvs/SetBool) stops and starts commanding; robot/new_episode
// (std_srvs/Trigger) starts the controller's windows afresh at the next observation.
// /tla/deploy/status reports the counts and latencies once a second.
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64MultiArray.h>
#include <std_msgs/String.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>
#include <tla_msgs/Action.h>
#include <tla_msgs/DeployStatus.h>
#include <tla_msgs/Observation.h>

#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tla_core/common/error.h"
#include "tla_core/deploy/observation_adapter.h"
#include "tla_core/deploy/robot_bridge.h"
#include "tla_core/envs/registry.h"
#include "tla_ros/conversions.h"
#include "tla_ros/node_config.h"
#include "tla_ros/node_health.h"
#include "tla_ros/queues.h"

namespace tla_ros {

namespace {

double now() { return ros::SteadyTime::now().toSec(); }

tla::ObservationAdapter load_adapter(const ros::NodeHandle& private_nh, const NodeConfig& config) {
  std::string path;
  private_nh.param<std::string>("adapter", path, "");
  if (path.empty()) {
    std::string dir;
    private_nh.param<std::string>("adapter_dir", dir, "");
    if (dir.empty()) throw tla::InvalidInput("~adapter: expected the observation adapter's YAML file");
    path = dir + "/" + config.train.env + ".yaml";
  }
  try {
    return tla::ObservationAdapter::from_yaml_file(path, config.state_dim);
  } catch (const tla::InvalidInput& e) {
    throw tla::InvalidInput("~adapter " + path + ": " + e.what());
  }
}

double observation_timeout(const ros::NodeHandle& private_nh) {
  double timeout = 0.5;
  private_nh.param("observation_timeout", timeout, timeout);
  return timeout;  // checked by the watchdog
}

tla::RobotBridge make_bridge(const ros::NodeHandle& private_nh, const NodeConfig& config, double timeout) {
  const std::unique_ptr<tla::Env> env = tla::make_env(config.train.env);
  if (env->discrete_actions() > 0) {
    throw tla::InvalidInput("env: " + config.train.env + " has discrete actions; expected a continuous-action task");
  }
  std::string safe = "zeros";
  private_nh.param<std::string>("safe_action", safe, safe);
  bool enabled = true;
  private_nh.param("enabled", enabled, enabled);
  return tla::RobotBridge(tla::CommandWatchdog(timeout, tla::CommandWatchdog::safe_command_from_string(safe),
                                               env->action_spec().low, env->action_spec().high),
                          enabled);
}

std_msgs::Float64MultiArray command_msg(const tla::Vector& command) {
  std_msgs::Float64MultiArray msg;
  msg.data.assign(command.data(), command.data() + command.size());
  return msg;
}

}  // namespace

class RobotBridgeNode {
 public:
  RobotBridgeNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh)
      : config_(load_node_config(nh)),
        health_(nh, "robot_bridge"),
        adapter_(load_adapter(private_nh, config_)),
        timeout_(observation_timeout(private_nh)),
        bridge_(make_bridge(private_nh, config_, timeout_)),
        nh_(nh) {
    observation_pub_ = nh.advertise<tla_msgs::Observation>("observation", kPerStepQueue);
    command_pub_ = nh.advertise<std_msgs::Float64MultiArray>("robot/command", kPerStepQueue);
    status_pub_ = nh.advertise<tla_msgs::DeployStatus>("deploy/status", kControlQueue);
    action_sub_ = nh.subscribe("action", kActionSubscriberQueue, &RobotBridgeNode::on_action, this,
                               ros::TransportHints().tcpNoDelay());
    ready_sub_ = nh.subscribe("ready", kReadyQueue, &RobotBridgeNode::on_ready, this);
    for (const char* name : {"slow_policy", "fast_policy", "switch"}) waiting_for_.insert(name);
    enable_srv_ = nh.advertiseService("robot/enable", &RobotBridgeNode::on_enable, this);
    new_episode_srv_ = nh.advertiseService("robot/new_episode", &RobotBridgeNode::on_new_episode, this);
    // The watchdog looks ten times per timeout: the safe command starts at most a tenth late.
    watchdog_timer_ = nh.createWallTimer(ros::WallDuration(timeout_ / 10.0), &RobotBridgeNode::on_watchdog, this);
    status_timer_ = nh.createWallTimer(ros::WallDuration(1.0), &RobotBridgeNode::on_status, this);
    ROS_INFO("robot_bridge: %s controller, %d observation entries from %s, commands on %s (%s), timeout %.3f s",
             config_.train.env.c_str(), adapter_.size(),
             adapter_.source() == tla::ObservationAdapter::Source::kJointState ? "a JointState" : "a Float64MultiArray",
             command_pub_.getTopic().c_str(), bridge_.enabled() ? "enabled" : "disabled until robot/enable", timeout_);
  }

 private:
  // The robot is listened to only once the controller can answer: an observation before that
  // would go unanswered, and the robot's own start waits for this subscription.
  void on_ready(const std_msgs::String::ConstPtr& msg) {
    waiting_for_.erase(msg->data);
    if (!waiting_for_.empty() || robot_sub_) return;
    if (adapter_.source() == tla::ObservationAdapter::Source::kJointState) {
      robot_sub_ = nh_.subscribe("robot/joint_states", kPerStepSubscriberQueue, &RobotBridgeNode::on_joint_state, this,
                                 ros::TransportHints().tcpNoDelay());
    } else {
      robot_sub_ = nh_.subscribe("robot/observation", kPerStepSubscriberQueue, &RobotBridgeNode::on_array, this,
                                 ros::TransportHints().tcpNoDelay());
    }
    ROS_INFO("robot_bridge: the controller is ready; listening on %s", robot_sub_.getTopic().c_str());
  }

  void on_joint_state(const sensor_msgs::JointState::ConstPtr& msg) {
    const double arrived = now();
    adapt(arrived, [&] { return adapter_.from_joint_state(msg->name, msg->position, msg->velocity, msg->effort); });
  }

  void on_array(const std_msgs::Float64MultiArray::ConstPtr& msg) {
    const double arrived = now();
    adapt(arrived, [&] { return adapter_.from_array(msg->data); });
  }

  template <typename Adapt>
  void adapt(double arrived, const Adapt& adapt_message) {
    tla::Vector state;
    try {
      state = adapt_message();
    } catch (const std::exception& e) {
      ++rejected_;
      health_.count_malformed();
      // Each new reason is logged; the same one again at most once a second (a robot at 1 kHz).
      const double at = now();
      if (e.what() != last_rejection_ || at - last_rejection_at_ >= 1.0) {
        ROS_ERROR("robot_bridge: rejected the robot's observation: %s", e.what());
        last_rejection_ = e.what();
        last_rejection_at_ = at;
      }
      return;
    }
    const bool first = bridge_.observations() == 0;
    const bool was_timed_out = bridge_.timed_out();
    const tla::Observation obs = bridge_.observe(state, arrived);
    if (first) {
      ROS_INFO("robot_bridge: the robot's first observation; the controller acts");
    } else if (was_timed_out) {
      ROS_INFO("robot_bridge: observations are back; the controller acts again, from episode %lu",
               static_cast<unsigned long>(obs.episode));
    }
    publish_shared(observation_pub_, to_msg(obs));
  }

  void on_action(const ros::MessageEvent<const tla_msgs::Action>& event) {
    if (!health_.from_owner(event, Owner::kSwitch, "action")) return;
    const tla_msgs::Action& msg = *event.getMessage();
    std::optional<tla::Vector> command;
    try {
      const tla::ExecutedAction action = from_msg(msg, config_.action_dim);
      command = bridge_.on_action(action.episode, action.step, action.action, action.fast, now());
    } catch (const std::exception& e) {
      ++rejected_;
      health_.count_malformed();
      ROS_ERROR("robot_bridge: rejected the action of episode %lu step %u: %s", static_cast<unsigned long>(msg.episode),
                msg.step, e.what());
      return;
    }
    if (command) publish_shared(command_pub_, command_msg(*command));
  }

  void on_watchdog(const ros::WallTimerEvent&) {
    const tla::CommandWatchdog::Check check = bridge_.check(now());
    if (check.timed_out_now && bridge_.observations() == 0) {
      ROS_INFO("robot_bridge: waiting for the robot's first observation on %s; sending the safe command meanwhile",
               robot_sub_ ? robot_sub_.getTopic().c_str() : "its topic");
    } else if (check.timed_out_now) {
      ROS_WARN("robot_bridge: no robot observation on %s for %.3f s; sending the safe command until they return",
               robot_sub_ ? robot_sub_.getTopic().c_str() : "the robot's topic", timeout_);
    }
    if (check.safe && bridge_.enabled()) publish_shared(command_pub_, command_msg(*check.safe));
  }

  bool on_enable(std_srvs::SetBool::Request& request, std_srvs::SetBool::Response& response) {
    const std::optional<tla::Vector> stop = bridge_.set_enabled(request.data);
    if (stop) publish_shared(command_pub_, command_msg(*stop));
    response.success = true;
    response.message = request.data ? "commanding" : "stopped commanding (the safe command was sent once)";
    ROS_INFO("robot_bridge: %s", response.message.c_str());
    return true;
  }

  bool on_new_episode(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& response) {
    bridge_.new_episode();
    response.success = true;
    response.message = "the next observation starts episode " + std::to_string(bridge_.episode() + 1);
    return true;
  }

  void on_status(const ros::WallTimerEvent&) {
    tla_msgs::DeployStatus status;
    status.enabled = bridge_.enabled();
    status.timed_out = bridge_.timed_out();
    status.episode = bridge_.episode();
    status.observations = bridge_.observations();
    status.rejected = rejected_;
    status.commands = bridge_.commands();
    status.late_actions = bridge_.late_actions();
    status.slow_steps = bridge_.slow_latency().count();
    status.fast_steps = bridge_.fast_latency().count();
    status.slow_latency_p50 = bridge_.slow_latency().percentile(0.5);
    status.slow_latency_p99 = bridge_.slow_latency().percentile(0.99);
    status.fast_latency_p50 = bridge_.fast_latency().percentile(0.5);
    status.fast_latency_p99 = bridge_.fast_latency().percentile(0.99);
    publish_shared(status_pub_, status);
  }

  NodeConfig config_;
  NodeHealth health_;
  tla::ObservationAdapter adapter_;
  double timeout_;
  tla::RobotBridge bridge_;
  ros::NodeHandle nh_;
  std::uint64_t rejected_ = 0;
  std::string last_rejection_;
  double last_rejection_at_ = 0.0;
  std::set<std::string> waiting_for_;
  ros::Publisher observation_pub_, command_pub_, status_pub_;
  ros::Subscriber action_sub_, ready_sub_, robot_sub_;
  ros::ServiceServer enable_srv_, new_episode_srv_;
  ros::WallTimer watchdog_timer_, status_timer_;
};

}  // namespace tla_ros

#ifdef TLA_NODELET
#include "tla_ros/nodelet.h"
TLA_ROS_EXPORT_NODELET(RobotBridgeNode)
#else
int main(int argc, char** argv) { return tla_ros::run_node<tla_ros::RobotBridgeNode>(argc, argv, "robot_bridge"); }
#endif
