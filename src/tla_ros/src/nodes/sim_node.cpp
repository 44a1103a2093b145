// sim: runs the environments. Publishes /tla/observation after every reset and env step,
// /tla/episode per finished episode and /clock (simulated time); steps on /tla/action from the
// switch. Actions of the wrong length, non-finite, or for another (episode, step) are rejected
// with an error and the env waits for a valid one; a repeat of the last step's action changes
// nothing. When the action has not come within stall_timeout it sends the observation again.
// At each checkpoint it sends its state to the learner (/tla/sim/checkpoint); the learner's
// /tla/sim/resume sends it back to a checkpoint (or the start) in a new generation. As a node
// process it ends the launch (it is required) once the learner reports the run complete.
// In the asynchronous mode (sync=false) it steps on a wall timer at control_rate × time_scale
// instead (tla_core/run/clocked_sim.h): a step whose action has not come by its tick applies
// the held action, says so in the next observation's held_action and counts a deadline miss
// in /tla/episode; it sends nothing again and never goes back: the learner's checkpoints there
// have no sim part, and a restarted learner takes the sims up where they are.
// With ~mode:=robot it is a robot for a deployed controller instead (tla_ros/robot_sim.h).
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/String.h>
#include <tla_msgs/Action.h>
#include <tla_msgs/EpisodeStats.h>
#include <tla_msgs/LearnerStatus.h>
#include <tla_msgs/Observation.h>
#include <tla_msgs/SimState.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tla_core/common/archive.h"
#include "tla_core/common/error.h"
#include "tla_core/run/components.h"
#include "tla_core/run/checkpoint_schedule.h"
#include "tla_core/run/clocked_sim.h"
#include "tla_core/run/sim_driver.h"
#include "tla_ros/conversions.h"
#include "tla_ros/launch_end.h"
#include "tla_ros/node_config.h"
#include "tla_ros/node_health.h"
#include "tla_ros/queues.h"
#include "tla_ros/robot_sim.h"

namespace tla_ros {

class SimNode {
 public:
  SimNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh)
      : config_(load_node_config(nh)), health_(nh, "sim"), schedule_(config_.train.checkpoint_period()) {
    // Who ends the launch when the run is complete: a sim in its own process; in a manager, the
    // learner beside it, unless it is elsewhere (~ends_launch, join.launch).
    private_nh.param("ends_launch", ends_launch_, ros::this_node::getName() == private_nh.getNamespace());
    driver_ = tla::make_sim_driver(config_.train);
    dt_ = driver_->train_env().dt();
    if (!config_.train.sync) clocked_.emplace(*driver_);
    std::string ready_nodes = "slow_policy fast_policy switch learner";
    nh.param("ready_nodes", ready_nodes, ready_nodes);
    std::istringstream names(ready_nodes);
    for (std::string name; names >> name;) waiting_for_.insert(name);
    nh.param("resume", wait_for_resume_, false);
    ready_sub_ = nh.subscribe("ready", kReadyQueue, &SimNode::on_ready, this);
    observation_pub_ = nh.advertise<tla_msgs::Observation>("observation", kPerStepQueue);
    episode_pub_ = nh.advertise<tla_msgs::EpisodeStats>("episode", kPerStepQueue);
    checkpoint_pub_ = nh.advertise<tla_msgs::SimState>("sim/checkpoint", kControlQueue);
    clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", kControlQueue);
    action_sub_ = nh.subscribe("action", kActionSubscriberQueue, &SimNode::on_action, this, ros::TransportHints().tcpNoDelay());
    resume_sub_ = nh.subscribe("sim/resume", kControlQueue, &SimNode::on_resume, this);
    status_sub_ = nh.subscribe("learner/status", kControlQueue, &SimNode::on_learner_status, this);
    nh_ = nh;
    nh.setParam("resolved_config", config_.train.to_yaml());
    if (clocked_ && wait_for_resume_) {
      throw tla::InvalidInput("resume: the asynchronous mode's sims do not go back to a checkpoint; expected sync=true");
    }
    ROS_INFO("sim: %s, %lu training steps, seed %lu, %s mode%s", config_.train.env.c_str(),
             static_cast<unsigned long>(config_.train.steps), static_cast<unsigned long>(config_.train.seed),
             config_.train.sync ? "sync" : "async", wait_for_resume_ ? ", resuming" : "");
    if (clocked_) {
      const double rate = config_.train.steps_per_second(dt_);
      ROS_INFO("sim: async: a step every %.2f ms of wall time (%.1f Hz of env time x %.2f); actor group %d of %d",
               1e3 / (rate * config_.train.time_scale), rate, config_.train.time_scale, config_.train.actor_group,
               config_.train.actor_groups);
    }
    start_timer_ = nh.createWallTimer(ros::WallDuration(0.05), &SimNode::try_start, this);
  }

 private:
  void try_start(const ros::WallTimerEvent&) {
    if (started_) return;
    if (!waiting_for_.empty() || action_sub_.getNumPublishers() == 0 || episode_pub_.getNumSubscribers() == 0 ||
        (wait_for_resume_ && !resume_)) {
      std::string missing;
      for (const auto& name : waiting_for_) missing += " " + name;
      ROS_INFO_THROTTLE(5.0, "sim: waiting for the graph (not ready yet:%s; %u action publishers%s)",
                        missing.empty() ? " -" : missing.c_str(), action_sub_.getNumPublishers(),
                        wait_for_resume_ && !resume_ ? "; the learner's resume point" : "");
      return;
    }
    // Let the remaining connections (gate, weights) settle before the first message.
    if (++settle_ticks_ < 10) return;
    started_ = true;
    start_timer_.stop();
    started_at_ = ros::WallTime::now();
    if (resume_) {
      go_back(*resume_);
    } else {
      ROS_INFO("sim: graph connected, starting");
      publish(driver_->start());
    }
    if (clocked_) {
      const double period = 1.0 / (config_.train.steps_per_second(dt_) * config_.train.time_scale);
      tick_timer_ = nh_.createWallTimer(ros::WallDuration(period), &SimNode::on_tick, this);
    }
  }

  // The asynchronous mode's step, at every tick.
  void on_tick(const ros::WallTimerEvent&) {
    tla::ClockedSim::Tick tick;
    try {
      tick = clocked_->tick();
    } catch (const std::exception& e) {
      // The held action is one the env took already: this is not the input's fault.
      ROS_ERROR_THROTTLE(1.0, "sim: the step at the tick failed: %s", e.what());
      return;
    }
    if (tick.events.empty()) return;
    ++env_steps_;
    if (driver_->finished()) {
      tick_timer_.stop();
      ROS_INFO("sim: %lu deadline misses, %lu late actions", static_cast<unsigned long>(clocked_->deadline_misses()),
               static_cast<unsigned long>(clocked_->late_actions()));
      say_finished();
    }
    publish(tick.events, tick.held_action);
  }

  void on_ready(const std_msgs::String::ConstPtr& msg) { waiting_for_.erase(msg->data); }

  // The learner's point to go on from: before the start, the run's (resume:=true); later, a
  // rewind after the learner restarted (a newer generation).
  void on_resume(const ros::MessageEvent<const tla_msgs::SimState>& event) {
    if (!health_.from_owner(event, Owner::kLearner, "sim/resume")) return;
    if (clocked_) {
      health_.count_malformed();
      ROS_ERROR("sim: ignored a resume point: the asynchronous mode does not go back to checkpoints");
      return;
    }
    const tla_msgs::SimState& msg = *event.getMessage();
    if (msg.generation <= generation_ && (started_ || resume_)) {
      health_.count_duplicate();
      return;
    }
    resume_ = msg;
    if (started_) go_back(msg);
  }

  void on_learner_status(const ros::MessageEvent<const tla_msgs::LearnerStatus>& event) {
    if (!health_.from_owner(event, Owner::kLearner, "learner/status")) return;
    if (!event.getMessage()->run_complete || !ends_launch_ || end_timer_.isValid()) return;
    health_.stop_waiting();
    ROS_DEBUG("sim: the learner reports the run complete; ending the launch");
    // A moment later: the recorder and other listeners still take the last messages.
    end_timer_ = nh_.createWallTimer(ros::WallDuration(0.5), [](const ros::WallTimerEvent&) { end_launch(); }, true);
  }

  void go_back(const tla_msgs::SimState& point) {
    auto driver = tla::make_sim_driver(config_.train);
    std::vector<tla::SimEvent> events;
    try {
      if (point.state.empty()) {
        events = driver->start();
      } else {
        const std::string bytes(point.state.begin(), point.state.end());
        tla::ArchiveReader in(bytes, "the learner's resume point");
        events = driver->resume(in);
        in.expect_done();
      }
    } catch (const std::exception& e) {
      health_.count_malformed();
      ROS_ERROR("sim: rejected the resume point of generation %u: %s", point.generation, e.what());
      return;
    }
    driver_ = std::move(driver);
    generation_ = point.generation;
    health_.set_generation(generation_);
    schedule_ = tla::CheckpointSchedule(config_.train.checkpoint_period());
    if (!point.state.empty()) schedule_.taken(point.total_steps);
    since_checkpoint_.clear();
    last_stepped_.reset();
    last_observation_.reset();
    checkpoint_observation_.reset();
    ROS_INFO("sim: generation %u, going on from %lu training steps", generation_,
             static_cast<unsigned long>(driver_->total_steps()));
    publish(events);
  }

  void on_action(const ros::MessageEvent<const tla_msgs::Action>& event) {
    if (!health_.from_owner(event, Owner::kSwitch, "action")) return;
    const tla_msgs::Action& msg = *event.getMessage();
    if (!started_ || driver_->finished()) return;
    const tla::Observation before = driver_->current();
    const auto reject = [&](const std::exception& e) {
      health_.count_malformed();
      ROS_ERROR("sim: rejected action (episode %lu step %u): %s; still waiting for episode %lu step %d",
                static_cast<unsigned long>(msg.episode), msg.step, e.what(), static_cast<unsigned long>(before.episode),
                before.step);
    };
    // Content first, so a malformed action is reported as such whatever its ids.
    tla::ExecutedAction action;
    try {
      action = from_msg(msg, config_.action_dim);
    } catch (const std::exception& e) {
      reject(e);
      return;
    }
    if (clocked_) {
      try {
        clocked_->offer(action);  // an action after its deadline is counted, and dropped
      } catch (const std::exception& e) {
        reject(e);
      }
      return;
    }
    if (last_stepped_ && last_stepped_->first == msg.episode && last_stepped_->second == msg.step) {
      health_.count_duplicate();  // the answer to an observation sent again
      return;
    }
    std::vector<tla::SimEvent> events;
    try {
      events = driver_->on_action(action);
    } catch (const std::exception& e) {
      reject(e);
      return;
    }
    last_stepped_ = std::make_pair(before.episode, static_cast<std::uint32_t>(before.step));
    ++env_steps_;
    // Said before the last episode goes out: the learner's final table, which that episode
    // brings, is the run's last line.
    if (driver_->finished()) say_finished();
    publish(events);
  }

  void say_finished() {
    health_.stop_waiting();
    const double wall = (ros::WallTime::now() - started_at_).toSec();
    // The graph's speed, evaluation episodes included (scripts/graph_benchmark reads this line).
    ROS_INFO("sim: run finished after %lu training steps; %lu env steps in %.3f s (%.1f env steps/s)",
             static_cast<unsigned long>(driver_->total_steps()), static_cast<unsigned long>(env_steps_), wall,
             static_cast<double>(env_steps_) / std::max(wall, 1e-9));
  }

  // held: the action the sim applied at the step these events follow, when the switch's missed
  // its deadline (the asynchronous mode); the step's observation says so.
  void publish(const std::vector<tla::SimEvent>& events, const tla::Vector& held = tla::Vector()) {
    bool first_observation = true;
    for (const auto& event : events) {
      if (const auto* obs = std::get_if<tla::Observation>(&event)) {
        if (!clocked_ && schedule_.due(*obs)) send_checkpoint(*obs);
        tla_msgs::Observation msg = to_msg(*obs);
        msg.generation = generation_;
        if (first_observation) msg.held_action = to_floats(held);
        first_observation = false;
        if (obs->act) last_observation_ = msg;
        publish_shared(observation_pub_, msg);
      } else {
        tla_msgs::EpisodeStats msg = to_msg(std::get<tla::EpisodeSummary>(event));
        msg.generation = generation_;
        since_checkpoint_.push_back(msg);
        publish_shared(episode_pub_, msg);
      }
    }
    rosgraph_msgs::Clock clock;
    clock.clock.fromSec(static_cast<double>(driver_->total_steps()) * dt_);
    publish_shared(clock_pub_, clock);
    if (!clocked_ && !driver_->finished()) {
      const tla::Observation& waiting = driver_->current();
      health_.wait_for("the action of episode " + std::to_string(waiting.episode) + " step " +
                           std::to_string(waiting.step),
                       Owner::kSwitch, [this] { send_again(); });
    }
  }

  // The checkpoint's part the learner cannot know: the driver's state, before the observation
  // the checkpoint is taken at.
  void send_checkpoint(const tla::Observation& obs) {
    tla::ArchiveWriter out;
    driver_->save(out);
    tla_msgs::SimState msg;
    msg.generation = generation_;
    msg.total_steps = obs.total_steps;
    msg.episodes = driver_->episodes_ended();
    msg.state.assign(out.bytes().begin(), out.bytes().end());
    schedule_.taken(obs.total_steps);
    last_checkpoint_ = msg;
    checkpoint_observation_ = std::make_pair(obs.episode, static_cast<std::uint32_t>(obs.step));
    checkpoint_episodes_ = since_checkpoint_;
    since_checkpoint_.clear();
    publish_shared(checkpoint_pub_, msg);
  }

  // After a stall: the observation the sim waits at again; at a checkpoint's observation, the
  // checkpoint's part and the episodes since the one before too, in case one of them was lost.
  void send_again() {
    if (!last_observation_) return;
    health_.count_resent();
    const bool at_checkpoint = checkpoint_observation_ && checkpoint_observation_->first == last_observation_->episode &&
                               checkpoint_observation_->second == last_observation_->step;
    if (at_checkpoint && last_checkpoint_) {
      for (const auto& episode : checkpoint_episodes_) publish_shared(episode_pub_, episode);
      publish_shared(checkpoint_pub_, *last_checkpoint_);
    }
    publish_shared(observation_pub_, *last_observation_);
  }

  NodeConfig config_;
  NodeHealth health_;
  tla::CheckpointSchedule schedule_;
  std::unique_ptr<tla::SimDriver> driver_;
  std::optional<tla::ClockedSim> clocked_;  // the asynchronous mode's, over driver_
  ros::WallTimer tick_timer_;
  double dt_ = 0.0;
  bool started_ = false;
  bool wait_for_resume_ = false;
  std::optional<tla_msgs::SimState> resume_;  // the learner's resume point, once received
  std::uint32_t generation_ = 0;
  ros::WallTime started_at_;
  std::uint64_t env_steps_ = 0;  // training and evaluation
  int settle_ticks_ = 0;
  std::optional<std::pair<std::uint64_t, std::uint32_t>> last_stepped_;  // (episode, step) of the last action taken
  std::optional<tla_msgs::Observation> last_observation_;                // the one the sim waits at
  std::optional<tla_msgs::SimState> last_checkpoint_;
  std::optional<std::pair<std::uint64_t, std::uint32_t>> checkpoint_observation_;
  std::vector<tla_msgs::EpisodeStats> since_checkpoint_;     // episodes since the last checkpoint
  std::vector<tla_msgs::EpisodeStats> checkpoint_episodes_;  // those before the last checkpoint
  ros::Publisher observation_pub_, episode_pub_, checkpoint_pub_, clock_pub_;
  ros::Subscriber action_sub_, resume_sub_, status_sub_;
  ros::NodeHandle nh_;
  bool ends_launch_ = false;  // once the learner reports the run complete
  ros::WallTimer end_timer_;
  ros::Subscriber ready_sub_;
  std::set<std::string> waiting_for_;  // nodes of ready_nodes not announced yet
  ros::WallTimer start_timer_;
};

// The sim of the graph (~mode graph, the default), or a robot (~mode robot).
class SimProcess {
 public:
  SimProcess(ros::NodeHandle& nh, ros::NodeHandle& private_nh) {
    std::string mode;
    private_nh.param<std::string>("mode", mode, "graph");
    if (mode == "graph") {
      graph_.emplace(nh, private_nh);
    } else if (mode == "robot") {
      robot_.emplace(nh, private_nh);
    } else {
      throw tla::InvalidInput("~mode: expected graph or robot, got '" + mode + "'");
    }
  }

 private:
  std::optional<SimNode> graph_;
  std::optional<RobotSim> robot_;
};

}  // namespace tla_ros

#ifdef TLA_NODELET
#include "tla_ros/nodelet.h"
TLA_ROS_EXPORT_NODELET(SimNode)  // the robot mode runs as a process of its own
#else
int main(int argc, char** argv) { return tla_ros::run_node<tla_ros::SimProcess>(argc, argv, "sim"); }
#endif
