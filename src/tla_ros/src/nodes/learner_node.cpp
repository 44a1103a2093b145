// learner: consumes /tla/transition, trains the slow TD3, the gate and the fast TD3, and
// publishes versioned weights on /tla/weights/{slow,fast,gate} (tla_ros/weights_publisher.h):
// a network an update changed goes out when a policy may act with it at the observation the
// graph waits at (it watches /tla/observation). It publishes its progress on
// /tla/learner/status. It collects the evaluations from /tla/episode into the run directory and
// reports the run complete after the final evaluation. It writes the checkpoints the run resumes
// from, with the sim's part of each (/tla/sim/checkpoint). Started with resume (train.launch
// resume:=true), or restarted by roslaunch after it died, it goes on from the newest checkpoint
// and sends the sim back to it (/tla/sim/resume) in a new generation. With weights_dir it
// evaluates a run directory's weights instead of learning. The run itself is
// tla_core/run/learner_run.h; this node converts its messages.
// In the asynchronous mode (sync=false) its updates run on a thread of their own, the newest
// weights go out at most weights_rate times a second, and with actor_groups > 1 it takes the
// transitions and episodes of every group (the namespaces in ~actor_namespaces, by default
// /actor_0 ... /actor_{N-1}); only the first group evaluates. Its checkpoints hold no sim part:
// restarted, it goes on from the newest with the sims that kept running.
#include <tla_msgs/EpisodeStats.h>
#include <tla_msgs/LearnerStatus.h>
#include <tla_msgs/Observation.h>
#include <tla_msgs/SimState.h>
#include <tla_msgs/Transition.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tla_core/common/error.h"
#include "tla_core/run/crash_point.h"
#include "tla_core/run/learner_run.h"
#include "tla_ros/conversions.h"
#include "tla_ros/launch_end.h"
#include "tla_ros/node_config.h"
#include "tla_ros/node_health.h"
#include "tla_ros/queues.h"
#include "tla_ros/weights_publisher.h"

namespace tla_ros {

class LearnerNode {
 public:
  LearnerNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh)
      : config_(load_node_config(nh)), health_(nh, "learner"), nh_(nh) {
    in_manager_ = ros::this_node::getName() != private_nh.getNamespace();
    tla::LearnerRun::Options options;
    options.run_dir = config_.run_dir;
    private_nh.param<std::string>("weights_dir", options.weights_dir, "");  // private: evaluate.launch sets it
    // Each start of this node counts (roslaunch keeps the parameter when it restarts the node):
    // a restart goes on from the newest checkpoint, in the next generation of the run. The
    // asynchronous mode's sims never go back, so its generation stays the sims' first.
    int incarnation = 0;
    private_nh.param("incarnation", incarnation, 0);
    private_nh.setParam("incarnation", incarnation + 1);
    options.generation = generation_ = config_.train.sync ? static_cast<std::uint32_t>(incarnation) : 0;
    health_.set_generation(generation_);
    nh.param("run_complete", options.complete, false);
    std::string crash_at;  // fault injection for the tests (run/crash_point.h)
    private_nh.param<std::string>("crash_at", crash_at, "");
    if (!crash_at.empty()) options.crash_hook = tla::crash_point(crash_at);
    bool resume = false;
    nh.param("resume", resume, false);
    run_.emplace(config_.train, options, events(), [] { return ros::SteadyTime::now().toSec(); });
    // What actor groups joining from other hosts take (join.launch).
    nh.setParam("resolved_config", config_.train.to_yaml());
    weights_.emplace(nh, generation_);
    status_pub_ = nh.advertise<tla_msgs::LearnerStatus>("learner/status", kControlQueue);
    if (run_->complete()) {
      ROS_INFO("learner: the run in %s is complete; nothing to do", config_.run_dir.c_str());
    } else if (run_->asynchronous()) {
      subscribe_actor_groups(nh, private_nh);
      double weights_rate = 50.0;
      private_nh.param("weights_rate", weights_rate, weights_rate);
      if (!(weights_rate > 0.0)) throw tla::InvalidInput("~weights_rate: expected a rate > 0 in Hz");
      if (resume) throw tla::InvalidInput("resume: the asynchronous mode's sims do not go back to a checkpoint; expected sync=true (a learner restarted by roslaunch goes on from its own)");
      if (incarnation > 0) run_->resume();
      send_newest();
      weights_timer_ = nh.createWallTimer(ros::WallDuration(1.0 / weights_rate), [this](const ros::WallTimerEvent&) { send_newest(); });
    } else if (run_->learning()) {
      resume_pub_ = nh.advertise<tla_msgs::SimState>("sim/resume", kLatestOnlyQueue, true);
      if (resume || incarnation > 0) send_sim_back(run_->resume());
      send({true, true, true}, true);
      // Queue without limit: in sync mode a dropped transition, or an observation the learner
      // must send weights for, would stall the graph.
      transition_subs_.push_back(subscribe_transitions(nh, "transition", 0));
      observation_sub_ = nh.subscribe("observation", kEveryMessageQueue, &LearnerNode::on_observation, this,
                                      ros::TransportHints().tcpNoDelay());
      // Unbounded too: the training waits for the sim's part of a checkpoint, and a flood of
      // foreign messages on the topic (forged_input_test) must not push it out of a short queue.
      sim_part_sub_ = nh.subscribe("sim/checkpoint", kEveryMessageQueue, &LearnerNode::on_sim_part, this);
    } else {
      send({true, true, true}, true);
      ROS_INFO("learner: evaluating the weights in %s", options.weights_dir.c_str());
    }
    if (episode_subs_.empty()) {
      episode_subs_.push_back(nh.subscribe("episode", kPerStepSubscriberQueue, &LearnerNode::on_episode, this));
    }
    status_timer_ = nh.createWallTimer(ros::WallDuration(1.0), &LearnerNode::on_status_timer, this);
    ready_ = ReadyAnnouncement(nh, private_nh);
    ROS_INFO("learner: %s, batch %d, start learning after %lu steps, run dir %s", config_.train.env.c_str(),
             config_.train.batch_size, static_cast<unsigned long>(config_.train.start_steps), config_.run_dir.c_str());
  }

 private:
  tla::LearnerRun::Events events() {
    tla::LearnerRun::Events events;
    events.info = [](const std::string& line) { ROS_INFO("learner: %s", line.c_str()); };
    events.warn = [](const std::string& line) { ROS_WARN("learner: %s", line.c_str()); };
    events.error = [](const std::string& line) { ROS_ERROR("learner: %s", line.c_str()); };
    events.send_weights = [this](const tla::NetworkUse& wanted) { send(wanted, false); };
    events.checkpoint_waits = [this](const std::string& what) {
      if (what.empty()) health_.stop_waiting();
      else health_.wait_for(what, Owner::kSim);
    };
    events.completed = [this] { end_run_soon(); };
    return events;
  }

  // The asynchronous mode's inputs: each actor group's transitions (with its index) and episodes.
  void subscribe_actor_groups(ros::NodeHandle& nh, ros::NodeHandle& private_nh) {
    std::vector<std::string> groups;
    if (config_.train.actor_groups > 1) {
      for (int i = 0; i < config_.train.actor_groups; ++i) groups.push_back("/actor_" + std::to_string(i));
    } else {
      groups.push_back("");  // the learner's own namespace
    }
    private_nh.param("actor_namespaces", groups, groups);
    if (static_cast<int>(groups.size()) != config_.train.actor_groups) {
      throw tla::InvalidInput("~actor_namespaces: expected " + std::to_string(config_.train.actor_groups) +
                              " namespaces (actor_groups), got " + std::to_string(groups.size()));
    }
    for (std::size_t i = 0; i < groups.size(); ++i) {
      const std::string prefix = groups[i].empty() ? "" : groups[i] + "/";
      const auto group = static_cast<std::uint32_t>(i);
      transition_subs_.push_back(subscribe_transitions(nh, prefix + "transition", group));
      episode_subs_.push_back(nh.subscribe(prefix + "episode", kPerStepSubscriberQueue, &LearnerNode::on_episode, this));
    }
  }

  // A group's transitions, with the publisher's name (the event's) for the owner check.
  ros::Subscriber subscribe_transitions(ros::NodeHandle& nh, const std::string& topic, std::uint32_t group) {
    using Event = const ros::MessageEvent<const tla_msgs::Transition>&;
    const boost::function<void(Event)> callback = [this, group](Event event) { on_transition(event, group); };
    return nh.subscribe<tla_msgs::Transition, Event>(topic, kEveryMessageQueue, callback, ros::VoidConstPtr(),
                                                     ros::TransportHints().tcpNoDelay());
  }

  // The asynchronous mode: the newest weights, once each version.
  void send_newest() {
    const std::shared_ptr<const tla::LearnerSnapshot> newest = run_->weights_to_send();
    if (!newest) return;
    const std::uint64_t v = newest->version;
    weights_->publish({newest->slow, newest->fast, newest->gate, v, {v, v, v}}, {true, true, true}, true);
    run_->weights_sent();
  }

  void send_sim_back(const tla::LearnerRun::SimResume& point) {
    tla_msgs::SimState msg;
    msg.generation = generation_;
    msg.total_steps = point.step;
    msg.episodes = point.episodes;
    msg.state.assign(point.state.begin(), point.state.end());
    resume_pub_.publish(msg);
  }

  void send(const tla::NetworkUse& wanted, bool all) {
    const tla::Learner& learner = run_->learner();
    weights_->publish({learner.slow_actor(), learner.fast_actor(), learner.gate_network(), run_->version(),
                       run_->valid_through()},
                      wanted, all);
  }

  // Counts what became of a message in the node's health.
  void count(tla::Input input) {
    if (input == tla::Input::kDuplicate) health_.count_duplicate();
    if (input == tla::Input::kRejected) health_.count_malformed();
  }

  void on_transition(const ros::MessageEvent<const tla_msgs::Transition>& event, std::uint32_t group) {
    if (!health_.from_owner(event, Owner::kSwitch, "transition")) return;
    const tla_msgs::Transition& msg = *event.getMessage();
    if (msg.generation != generation_) return health_.count_duplicate();  // of the run before a rewind
    tla::StepRecord record;
    try {
      record = from_msg(msg);
    } catch (const std::exception& e) {
      health_.count_malformed();
      ROS_ERROR("learner: rejected transition (episode %lu step %u total_step %lu): %s",
                static_cast<unsigned long>(msg.episode), msg.step, static_cast<unsigned long>(msg.total_step), e.what());
      return;
    }
    record.actor = group;
    const bool training = run_->asynchronous() && !run_->training_ended();
    count(run_->add_transition(record, msg.gate_version));
    // The last training step: its weights are the final evaluation's, and go out now.
    if (training && run_->training_ended()) send_newest();
  }

  void on_sim_part(const ros::MessageEvent<const tla_msgs::SimState>& event) {
    if (!health_.from_owner(event, Owner::kSim, "sim/checkpoint")) return;
    const tla_msgs::SimState& msg = *event.getMessage();
    if (msg.generation != generation_) return health_.count_duplicate();
    run_->add_sim_part(msg.total_steps, msg.episodes, std::string(msg.state.begin(), msg.state.end()));
  }

  void on_observation(const ros::MessageEvent<const tla_msgs::Observation>& event) {
    if (!health_.from_owner(event, Owner::kSim, "observation")) return;
    const tla_msgs::Observation& msg = *event.getMessage();
    if (msg.generation != generation_) return;
    const std::optional<tla::Observation> obs = accepted_observation(msg, config_.state_dim, "learner");
    if (!obs) return health_.count_malformed();
    const tla::LearnerRun::Wanted wanted = run_->at_observation(*obs);
    if (!wanted.networks.any()) return;
    if (wanted.repeat) health_.count_resent();
    send(wanted.networks, wanted.repeat);
  }

  void on_episode(const ros::MessageEvent<const tla_msgs::EpisodeStats>& event) {
    if (!health_.from_owner(event, Owner::kSim, "episode")) return;
    const tla_msgs::EpisodeStats& msg = *event.getMessage();
    if (msg.generation != generation_) return health_.count_duplicate();
    count(run_->add_episode(from_msg(msg)));
    if (run_->asynchronous()) send_newest();  // the final evaluation ends the training
  }

  void end_run_soon() {
    // A restarted learner finds the run complete and leaves it so.
    if (run_->learning()) nh_.setParam("run_complete", true);
    publish_status();
    // In a manager the learner ends the launch (one process per node: the sim does, once the
    // status says so), a moment later: the other nodes (the recorder closing its bag) still
    // handle this last episode, and subscribers in other processes (rostopic, a test) still take
    // what the publishers queue for them.
    if (!in_manager_) return;
    shutdown_timer_ = nh_.createWallTimer(ros::WallDuration(1.0), [](const ros::WallTimerEvent&) { end_launch(); }, true);
  }

  void on_status_timer(const ros::WallTimerEvent&) { publish_status(); }

  void publish_status() {
    const double now = ros::SteadyTime::now().toSec();
    const double updates = static_cast<double>(run_->stats().updates);
    const double rate = last_status_ ? (updates - last_status_->updates) / std::max(1e-9, now - last_status_->at) : 0.0;
    last_status_ = StatusSample{now, updates};
    publish_shared(status_pub_, to_msg(*run_, generation_, rate));
    if (auto line = run_->progress()) ROS_INFO("learner: %s", line->c_str());
  }

  NodeConfig config_;
  NodeHealth health_;
  std::uint32_t generation_ = 0;
  std::optional<tla::LearnerRun> run_;
  std::optional<WeightsPublisher> weights_;
  ros::Publisher status_pub_, resume_pub_;
  ros::Subscriber observation_sub_, sim_part_sub_;
  std::vector<ros::Subscriber> transition_subs_, episode_subs_;  // one per actor group
  ReadyAnnouncement ready_;
  ros::WallTimer status_timer_, shutdown_timer_, weights_timer_;
  ros::NodeHandle nh_;
  bool in_manager_ = false;  // loaded as a nodelet (the process is the manager's)
  struct StatusSample {
    double at;
    double updates;
  };
  std::optional<StatusSample> last_status_;
};

}  // namespace tla_ros

#ifdef TLA_NODELET
#include "tla_ros/nodelet.h"
TLA_ROS_EXPORT_NODELET(LearnerNode)
#else
int main(int argc, char** argv) { return tla_ros::run_node<tla_ros::LearnerNode>(argc, argv, "learner"); }
#endif
