#include "tla_ros/robot_sim.h"

#include <sensor_msgs/JointState.h>
#include <std_srvs/Trigger.h>
#include <tla_msgs/EpisodeStats.h>

#include "tla_core/common/error.h"
#include "tla_core/run/components.h"
#include "tla_ros/conversions.h"
#include "tla_ros/launch_end.h"
#include "tla_ros/queues.h"

namespace tla_ros {

RobotSim::RobotSim(ros::NodeHandle& nh, ros::NodeHandle& private_nh) : config_(load_node_config(nh)), nh_(nh) {
  if (config_.train.steps != 0) {
    throw tla::InvalidInput("steps: the robot mode runs evaluation episodes only; expected steps=0, got " +
                            std::to_string(config_.train.steps));
  }
  driver_ = tla::make_sim_driver(config_.train);
  if (driver_->acting_env().joints().empty()) {
    throw tla::InvalidInput("env: " + config_.train.env + " has no joints to publish; the robot mode takes Pendulum-v1, "
                            "MountainCarContinuous-v0 and the MuJoCo tasks");
  }
  clocked_.emplace(*driver_);
  private_nh.param("ends_launch", ends_launch_, true);
  private_nh.param<std::string>("new_episode_service", new_episode_service_, "");
  const double dt = driver_->train_env().dt();
  period_ = 1.0 / (config_.train.steps_per_second(dt) * config_.train.time_scale);
  joints_pub_ = nh.advertise<sensor_msgs::JointState>("robot/joint_states", kPerStepQueue);
  episode_pub_ = nh.advertise<tla_msgs::EpisodeStats>("robot/episode", kPerStepQueue);
  command_sub_ = nh.subscribe("robot/command", kActionSubscriberQueue, &RobotSim::on_command, this,
                              ros::TransportHints().tcpNoDelay());
  ROS_INFO("sim: robot mode, %s, %d episodes on seed %lu, a step every %.2f ms of wall time; waiting for a controller",
           config_.train.env.c_str(), config_.train.eval_episodes, static_cast<unsigned long>(config_.train.seed + 100),
           period_ * 1e3);
  start_timer_ = nh.createWallTimer(ros::WallDuration(0.05), &RobotSim::try_start, this);
}

void RobotSim::try_start(const ros::WallTimerEvent&) {
  // A controller listens and commands: a deployed one subscribes once it can answer.
  if (joints_pub_.getNumSubscribers() == 0 || command_sub_.getNumPublishers() == 0) {
    ROS_INFO_THROTTLE(5.0, "sim: robot mode: waiting for a controller on %s and %s", joints_pub_.getTopic().c_str(),
                      command_sub_.getTopic().c_str());
    settle_ticks_ = 0;
    return;
  }
  if (++settle_ticks_ < 10) return;  // the other direction's connection settles too
  started_ = true;
  start_timer_.stop();
  ROS_INFO("sim: robot mode: a controller is connected, starting");
  driver_->start();
  publish_joints();
  tick_timer_ = nh_.createWallTimer(ros::WallDuration(period_), &RobotSim::on_tick, this);
}

void RobotSim::on_command(const std_msgs::Float64MultiArray::ConstPtr& msg) {
  if (!started_ || driver_->finished()) return;
  tla::ExecutedAction action;
  action.episode = driver_->current().episode;
  action.step = driver_->current().step;
  action.action = tla::Vector(static_cast<int>(msg->data.size()));
  for (std::size_t i = 0; i < msg->data.size(); ++i) action.action[static_cast<int>(i)] = static_cast<float>(msg->data[i]);
  try {
    clocked_->offer(action);  // for the step being acted on: a late one applies to the next
  } catch (const std::exception& e) {
    ++rejected_;
    ROS_ERROR_THROTTLE(1.0, "sim: robot mode: rejected a command: %s", e.what());
  }
}

void RobotSim::on_tick(const ros::WallTimerEvent&) {
  tla::ClockedSim::Tick tick;
  try {
    tick = clocked_->tick();
  } catch (const std::exception& e) {
    ROS_ERROR_THROTTLE(1.0, "sim: robot mode: the step failed: %s", e.what());
    return;
  }
  bool episode_ended = false;
  for (const auto& event : tick.events) {
    if (const auto* summary = std::get_if<tla::EpisodeSummary>(&event)) {
      episode_ended = true;
      ROS_INFO("sim: robot episode %lu: return %.6f, %d steps, %d held (no command in time)",
               static_cast<unsigned long>(summary->episode), summary->episode_return, summary->length,
               summary->deadline_misses);
      publish_shared(episode_pub_, to_msg(*summary));
    }
  }
  if (driver_->finished()) {
    tick_timer_.stop();
    ROS_INFO("sim: robot mode: %d episodes done, %lu held steps, %lu commands rejected", config_.train.eval_episodes,
             static_cast<unsigned long>(clocked_->deadline_misses()), static_cast<unsigned long>(rejected_));
    if (ends_launch_) {
      end_timer_ = nh_.createWallTimer(ros::WallDuration(0.5), [](const ros::WallTimerEvent&) { end_launch(); }, true);
    }
    return;
  }
  if (episode_ended && !new_episode_service_.empty()) {
    // Persistent: a call at each reset without a new connection each time (made again if it broke).
    if (!new_episode_.isValid()) new_episode_ = nh_.serviceClient<std_srvs::Trigger>(new_episode_service_, true);
    std_srvs::Trigger call;
    if (!new_episode_.call(call)) {
      ROS_WARN("sim: robot mode: %s did not answer; the controller goes on in its episode",
               new_episode_service_.c_str());
    }
  }
  if (!tick.events.empty()) publish_joints();
}

void RobotSim::publish_joints() {
  if (!driver_->current().act) return;
  sensor_msgs::JointState msg;
  msg.header.stamp = ros::Time::now();
  for (const tla::JointReading& joint : driver_->acting_env().joints()) {
    msg.name.push_back(joint.name);
    msg.position.push_back(joint.position);
    msg.velocity.push_back(joint.velocity);
  }
  publish_shared(joints_pub_, msg);
}

}  // namespace tla_ros
