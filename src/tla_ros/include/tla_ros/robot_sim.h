// The sim's robot mode (sim node, ~mode:=robot): the env as a robot would be, for running a
// deployed controller (deploy.launch) against it. It runs the config's evaluation episodes (the
// evaluation env, seeded seed + 100, as evaluate.launch) on the wall clock at control_rate ×
// time_scale: at each tick it steps with the newest command from robot/command
// (std_msgs/Float64MultiArray), or holds the last one when none came for this step, and
// publishes the env's joints as sensor_msgs/JointState on robot/joint_states. Each finished
// episode goes out on robot/episode and is logged; after the last it ends the launch. With
// ~new_episode_service set (deploy.launch's /tla/robot/new_episode) it calls that
// std_srvs/Trigger after each reset, as a robot's operator would, so the controller's windows
// start with the episode as they do in evaluate.launch.
#pragma once

#include <ros/ros.h>
#include <std_msgs/Float64MultiArray.h>

#include <memory>
#include <optional>
#include <string>

#include "tla_core/run/clocked_sim.h"
#include "tla_core/run/sim_driver.h"
#include "tla_ros/node_config.h"

namespace tla_ros {

class RobotSim {
 public:
  // Throws tla::InvalidInput for an env with no joints to publish, or training steps to run.
  RobotSim(ros::NodeHandle& nh, ros::NodeHandle& private_nh);

 private:
  void try_start(const ros::WallTimerEvent&);
  void on_tick(const ros::WallTimerEvent&);
  void on_command(const std_msgs::Float64MultiArray::ConstPtr& msg);
  void publish_joints();

  NodeConfig config_;
  std::unique_ptr<tla::SimDriver> driver_;
  std::optional<tla::ClockedSim> clocked_;
  double period_ = 0.0;  // wall seconds per step
  bool started_ = false;
  bool ends_launch_ = true;
  int settle_ticks_ = 0;
  std::uint64_t rejected_ = 0;
  ros::NodeHandle nh_;
  ros::Publisher joints_pub_, episode_pub_;
  ros::Subscriber command_sub_;
  std::string new_episode_service_;
  ros::ServiceClient new_episode_;
  ros::WallTimer start_timer_, tick_timer_, end_timer_;
};

}  // namespace tla_ros
