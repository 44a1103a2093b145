// sim: runs the environments. Publishes /tla/observation after every reset and env step,
// /tla/episode per finished episode and /clock (simulated time); steps on /tla/action.
// Actions of the wrong length, non-finite, or for another (episode, step) are rejected with an
// error and the env waits for a valid one.
#include <rosgraph_msgs/Clock.h>
#include <tla_msgs/Action.h>
#include <tla_msgs/EpisodeStats.h>
#include <tla_msgs/Observation.h>

#include <memory>

#include "tla_core/envs/registry.h"
#include "tla_core/run/sim_driver.h"
#include "tla_ros/conversions.h"
#include "tla_ros/node_config.h"

namespace tla_ros {

class SimNode {
 public:
  explicit SimNode(ros::NodeHandle& nh) : config_(load_node_config(nh)) {
    auto train_env = tla::make_env(config_.train.env);
    dt_ = train_env->dt();
    driver_ = std::make_unique<tla::SimDriver>(std::move(train_env), tla::make_env(config_.train.env),
                                               config_.train.sim_config());
    nh.param("expected_subscribers", expected_subscribers_, 3);
    observation_pub_ = nh.advertise<tla_msgs::Observation>("observation", 1000);
    episode_pub_ = nh.advertise<tla_msgs::EpisodeStats>("episode", 1000);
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
    if (static_cast<int>(observation_pub_.getNumSubscribers()) < expected_subscribers_ ||
        action_sub_.getNumPublishers() == 0 || episode_pub_.getNumSubscribers() == 0) {
      ROS_INFO_THROTTLE(5.0, "sim: waiting for the graph (%u/%d observation subscribers, %u action publishers)",
                        observation_pub_.getNumSubscribers(), expected_subscribers_, action_sub_.getNumPublishers());
      return;
    }
    // Let the remaining connections (gate, weights) settle before the first message.
    if (++settle_ticks_ < 10) return;
    started_ = true;
    start_timer_.stop();
    ROS_INFO("sim: graph connected, starting");
    publish(driver_->start());
  }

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
    if (driver_->finished()) ROS_INFO("sim: run finished after %lu training steps", static_cast<unsigned long>(driver_->total_steps()));
  }

  void publish(const std::vector<tla::SimEvent>& events) {
    for (const auto& event : events) {
      if (const auto* obs = std::get_if<tla::Observation>(&event)) {
        observation_pub_.publish(to_msg(*obs));
      } else {
        episode_pub_.publish(to_msg(std::get<tla::EpisodeSummary>(event)));
      }
    }
    rosgraph_msgs::Clock clock;
    clock.clock.fromSec(static_cast<double>(driver_->total_steps()) * dt_);
    clock_pub_.publish(clock);
  }

  NodeConfig config_;
  std::unique_ptr<tla::SimDriver> driver_;
  double dt_ = 0.0;
  int expected_subscribers_ = 3;
  bool started_ = false;
  int settle_ticks_ = 0;
  ros::Publisher observation_pub_, episode_pub_, clock_pub_;
  ros::Subscriber action_sub_;
  ros::WallTimer start_timer_;
};

}  // namespace tla_ros

int main(int argc, char** argv) { return tla_ros::run_node<tla_ros::SimNode>(argc, argv, "sim"); }
