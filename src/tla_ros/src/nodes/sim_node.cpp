// sim: runs the environments. Publishes /tla/observation after every reset and env step,
// /tla/episode per finished episode and /clock (simulated time); steps on /tla/action.
// Actions of the wrong length, non-finite, or for another (episode, step) are rejected with an
// error and the env waits for a valid one.
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/String.h>
#include <tla_msgs/Action.h>
#include <tla_msgs/EpisodeStats.h>
#include <tla_msgs/Observation.h>

#include <algorithm>
#include <memory>
#include <set>
#include <sstream>
#include <string>

#include "tla_core/envs/registry.h"
#include "tla_core/run/sim_driver.h"
#include "tla_ros/conversions.h"
#include "tla_ros/node_config.h"
#include "tla_ros/queues.h"

namespace tla_ros {

class SimNode {
 public:
  SimNode(ros::NodeHandle& nh, ros::NodeHandle& /*private_nh*/) : config_(load_node_config(nh)) {
    auto train_env = tla::make_env(config_.train.env);
    dt_ = train_env->dt();
    driver_ = std::make_unique<tla::SimDriver>(std::move(train_env), tla::make_env(config_.train.env),
                                               config_.train.sim_config());
    std::string ready_nodes = "slow_policy fast_policy switch learner";
    nh.param("ready_nodes", ready_nodes, ready_nodes);
    std::istringstream names(ready_nodes);
    for (std::string name; names >> name;) waiting_for_.insert(name);
    ready_sub_ = nh.subscribe("ready", 100, &SimNode::on_ready, this);
    observation_pub_ = nh.advertise<tla_msgs::Observation>("observation", kPerStepQueue);
    episode_pub_ = nh.advertise<tla_msgs::EpisodeStats>("episode", kPerStepQueue);
    clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
    action_sub_ = nh.subscribe("action", 100, &SimNode::on_action, this, ros::TransportHints().tcpNoDelay());
    nh.setParam("resolved_config", config_.train.to_yaml());
    ROS_INFO("sim: %s, %lu training steps, seed %lu, %s mode", config_.train.env.c_str(),
             static_cast<unsigned long>(config_.train.steps), static_cast<unsigned long>(config_.train.seed),
             config_.train.sync ? "sync" : "async");
    start_timer_ = nh.createWallTimer(ros::WallDuration(0.05), &SimNode::try_start, this);
  }

 private:
  void try_start(const ros::WallTimerEvent&) {
    if (started_) return;
    if (!waiting_for_.empty() || action_sub_.getNumPublishers() == 0 || episode_pub_.getNumSubscribers() == 0) {
      std::string missing;
      for (const auto& name : waiting_for_) missing += " " + name;
      ROS_INFO_THROTTLE(5.0, "sim: waiting for the graph (not ready yet:%s; %u action publishers)",
                        missing.empty() ? " -" : missing.c_str(), action_sub_.getNumPublishers());
      return;
    }
    // Let the remaining connections (gate, weights) settle before the first message.
    if (++settle_ticks_ < 10) return;
    started_ = true;
    start_timer_.stop();
    ROS_INFO("sim: graph connected, starting");
    started_at_ = ros::WallTime::now();
    publish(driver_->start());
  }

  void on_ready(const std_msgs::String::ConstPtr& msg) { waiting_for_.erase(msg->data); }

  void on_action(const tla_msgs::Action::ConstPtr& msg) {
    if (!started_ || driver_->finished()) return;
    try {
      publish(driver_->on_action(from_msg(*msg, config_.action_dim)));
    } catch (const std::exception& e) {
      ROS_ERROR("sim: rejected action (episode %lu step %u): %s; still waiting for episode %lu step %d",
                static_cast<unsigned long>(msg->episode), msg->step, e.what(),
                static_cast<unsigned long>(driver_->current().episode), driver_->current().step);
      return;
    }
    ++env_steps_;
    if (driver_->finished()) {
      const double wall = (ros::WallTime::now() - started_at_).toSec();
      // The graph's speed, evaluation episodes included (scripts/graph_benchmark reads this line).
      ROS_INFO("sim: run finished after %lu training steps; %lu env steps in %.3f s (%.1f env steps/s)",
               static_cast<unsigned long>(driver_->total_steps()), static_cast<unsigned long>(env_steps_), wall,
               static_cast<double>(env_steps_) / std::max(wall, 1e-9));
    }
  }

  void publish(const std::vector<tla::SimEvent>& events) {
    for (const auto& event : events) {
      if (const auto* obs = std::get_if<tla::Observation>(&event)) {
        publish_shared(observation_pub_, to_msg(*obs));
      } else {
        publish_shared(episode_pub_, to_msg(std::get<tla::EpisodeSummary>(event)));
      }
    }
    rosgraph_msgs::Clock clock;
    clock.clock.fromSec(static_cast<double>(driver_->total_steps()) * dt_);
    publish_shared(clock_pub_, clock);
  }

  NodeConfig config_;
  std::unique_ptr<tla::SimDriver> driver_;
  double dt_ = 0.0;
  bool started_ = false;
  ros::WallTime started_at_;
  std::uint64_t env_steps_ = 0;  // training and evaluation
  int settle_ticks_ = 0;
  ros::Publisher observation_pub_, episode_pub_, clock_pub_;
  ros::Subscriber action_sub_;
  ros::Subscriber ready_sub_;
  std::set<std::string> waiting_for_;  // nodes of ready_nodes not announced yet
  ros::WallTimer start_timer_;
};

}  // namespace tla_ros

#ifdef TLA_NODELET
#include "tla_ros/nodelet.h"
TLA_ROS_EXPORT_NODELET(SimNode)
#else
int main(int argc, char** argv) { return tla_ros::run_node<tla_ros::SimNode>(argc, argv, "sim"); }
#endif
