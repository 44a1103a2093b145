// learner: consumes /tla/transition, trains the slow TD3, the gate and the fast TD3, and
// publishes versioned weights on /tla/weights/{slow,fast,gate}: a network an update changed
// goes out when a policy may act with it at the observation the graph waits at (it watches
// /tla/observation; each new subscriber gets the latest, tla_ros/latest_publisher.h). It
// publishes its progress on /tla/learner/status. It collects the evaluations from
// /tla/episode into the run directory (the CSV files, weights at each evaluation, final weights)
// and reports the run complete after the final evaluation. It writes the checkpoints the run
// resumes from, with the sim's part of each (/tla/sim/checkpoint, run/checkpoint_assembly.h).
// Started with resume (train.launch resume:=true), or restarted by roslaunch after it died, it
// goes on from the newest checkpoint and sends the sim back to it (/tla/sim/resume) in a new
// generation. With weights_dir it evaluates a run directory's weights instead of learning.
#include <tla_msgs/EpisodeStats.h>
#include <tla_msgs/LearnerStatus.h>
#include <tla_msgs/Observation.h>
#include <tla_msgs/PolicyWeights.h>
#include <tla_msgs/SimState.h>
#include <tla_msgs/Transition.h>

#include <cstdio>
#include <cstdlib>
#include <deque>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <tuple>
#include <vector>

#include "tla_core/common/error.h"
#include "tla_core/common/worker_thread.h"
#include "tla_core/run/checkpoint_assembly.h"
#include "tla_core/run/components.h"
#include "tla_core/run/crash_point.h"
#include "tla_core/run/progress_line.h"
#include "tla_core/run/run_directory.h"
#include "tla_core/run/run_journal.h"
#include "tla_core/tla/learner.h"
#include "tla_core/sync/handshake.h"
#include "tla_ros/conversions.h"
#include "tla_ros/latest_publisher.h"
#include "tla_ros/node_config.h"
#include "tla_ros/node_health.h"
#include "tla_ros/queues.h"

namespace tla_ros {

class LearnerNode {
 public:
  LearnerNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh)
      : config_(load_node_config(nh)),
        health_(nh, "learner"),
        learner_(tla::make_learner(config_.train)),
        assembly_(config_.train.checkpoint_period(), config_.train.steps),
        demand_(config_.train.algo, config_.train.slow_period),
        nh_(nh) {
    in_manager_ = ros::this_node::getName() != private_nh.getNamespace();
    private_nh.param<std::string>("weights_dir", weights_dir_, "");  // private: evaluate.launch sets it on the node
    if (config_.run_dir.empty()) throw tla::InvalidInput("run_dir: expected a directory for the run's results");
    // Evaluating saved weights records nothing of the training run's files.
    journal_ = std::make_unique<tla::RunJournal>(config_.train, weights_dir_.empty() ? config_.run_dir : std::string());
    slow_pub_.advertise(nh, "weights/slow", kWeightsQueue);
    fast_pub_.advertise(nh, "weights/fast", kWeightsQueue);
    gate_pub_.advertise(nh, "weights/gate", kWeightsQueue);
    status_pub_ = nh.advertise<tla_msgs::LearnerStatus>("learner/status", kControlQueue);
    // Each start of this node counts (roslaunch keeps the parameter when it restarts the node):
    // a restart goes on from the newest checkpoint, in the next generation of the run.
    int incarnation = 0;
    private_nh.param("incarnation", incarnation, 0);
    private_nh.setParam("incarnation", incarnation + 1);
    generation_ = static_cast<std::uint32_t>(incarnation);
    health_.set_generation(generation_);
    bool resume = false;
    nh.param("resume", resume, false);
    std::string crash_at;  // fault injection for the tests (run/crash_point.h)
    private_nh.param<std::string>("crash_at", crash_at, "");
    if (!crash_at.empty()) crash_hook_ = tla::crash_point(crash_at);
    nh.param("run_complete", run_complete_, false);
    if (weights_dir_.empty() && run_complete_) {
      ROS_INFO("learner: the run in %s is complete; nothing to do", config_.run_dir.c_str());
    } else if (weights_dir_.empty()) {
      resume_pub_ = nh.advertise<tla_msgs::SimState>("sim/resume", kLatestOnlyQueue, true);
      if (resume || incarnation > 0) go_back_to_checkpoint();
      publish_weights(learner_->slow_actor(), learner_->fast_actor(), learner_->gate_network(), learner_->version(),
                      learner_->valid_through(), kEveryNetwork, true);
      // Queue without limit: in sync mode a dropped transition, or an observation the learner
      // must send weights for, would stall the graph.
      transition_sub_ = nh.subscribe("transition", kEveryMessageQueue, &LearnerNode::on_transition, this,
                                     ros::TransportHints().tcpNoDelay());
      observation_sub_ = nh.subscribe("observation", kEveryMessageQueue, &LearnerNode::on_observation, this,
                                      ros::TransportHints().tcpNoDelay());
      sim_part_sub_ = nh.subscribe("sim/checkpoint", kControlQueue, &LearnerNode::on_sim_part, this);
    } else {
      const std::string dir = weights_dir_;
      // Nothing updates these: they stay current through every version.
      constexpr std::uint64_t kForever = std::numeric_limits<std::uint64_t>::max();
      publish_weights(tla::load_network(dir + "/slow.bin"), tla::load_network(dir + "/fast.bin"),
                      tla::load_network(dir + "/gate.bin"), 0, {kForever, kForever, kForever}, kEveryNetwork, true);
      ROS_INFO("learner: evaluating the weights in %s", dir.c_str());
    }
    episode_sub_ = nh.subscribe("episode", kPerStepSubscriberQueue, &LearnerNode::on_episode, this);
    status_timer_ = nh.createWallTimer(ros::WallDuration(1.0), &LearnerNode::on_status_timer, this);
    started_ = ros::SteadyTime::now();
    // This process's rate: a resumed run's learner holds the transitions before its checkpoint.
    progress_.emplace(learner_->stats().transitions, config_.train.steps, learner_->stats());
    ready_ = ReadyAnnouncement(nh, private_nh);
    ROS_INFO("learner: %s, batch %d, start learning after %lu steps, run dir %s", config_.train.env.c_str(),
             config_.train.batch_size, static_cast<unsigned long>(config_.train.start_steps), config_.run_dir.c_str());
  }

 private:
  static constexpr tla::NetworkUse kEveryNetwork{true, true, true};

  // Resuming: the learner and the run's files as they were at the newest whole checkpoint, and
  // the sim sent back there (or to the start, if there is none).
  void go_back_to_checkpoint() {
    const auto log = [](const std::string& line) { ROS_WARN("learner: %s", line.c_str()); };
    const std::optional<tla::RunStateHeader> header = journal_->resume(*learner_, log);
    tla_msgs::SimState point;
    point.generation = generation_;
    const tla::RunRecorder& recorder = journal_->recorder();
    if (header) {
      assembly_.resumed_at(header->step);
      wall_before_ = header->wall_seconds;
      point.total_steps = header->step;
      point.episodes = recorder.episodes().size();
      point.state.assign(header->sim_state.begin(), header->sim_state.end());
      ROS_INFO("learner: generation %u goes on from %s (%lu training steps, %zu evaluations)", generation_,
               journal_->checkpoint_state_path(header->step).c_str(), static_cast<unsigned long>(header->step),
               recorder.evaluations().size());
    } else {
      ROS_INFO("learner: generation %u: no checkpoint in %s, the run starts from the beginning", generation_,
               journal_->checkpoint_directory().c_str());
    }
    for (const auto& episode : recorder.episodes()) recorded_episodes_.insert(episode.episode);
    resume_pub_.publish(point);
  }

  // Sends each wanted network whose last message has run out (or every one, with `all`),
  // stamped with the version through which it stays current.
  void publish_weights(const tla::Mlp& slow, const tla::Mlp& fast, const tla::Mlp& gate, std::uint64_t version,
                       const tla::ValidThrough& through, const tla::NetworkUse& wanted, bool all) {
    struct Due {
      const tla::Mlp& network;
      const char* agent;
      std::uint64_t through;
      std::uint64_t& sent_through;
      LatestPublisher<tla_msgs::PolicyWeights>& publisher;
      tla_msgs::PolicyWeights msg;
    };
    std::vector<Due> due;
    const auto add = [&](bool want, const tla::Mlp& network, const char* agent, std::uint64_t valid,
                         std::uint64_t& sent, LatestPublisher<tla_msgs::PolicyWeights>& publisher) {
      if (all || (want && sent < version)) due.push_back(Due{network, agent, valid, sent, publisher, {}});
    };
    add(wanted.slow, slow, "slow", through.slow, sent_through_.slow, slow_pub_);
    add(wanted.fast, fast, "fast", through.fast, sent_through_.fast, fast_pub_);
    add(wanted.gate, gate, "gate", through.gate, sent_through_.gate, gate_pub_);
    // Copying a network into its message is bound by writing 480 KB (Pendulum's actor) to memory
    // that is not in cache, about 4.5 GB/s a core here: with two or more due, the copier writes one.
    const auto copy = [this, version](Due& d) {
      d.msg = to_msg(d.network, d.agent, version, d.through);
      d.msg.generation = generation_;
    };
    if (due.size() > 1) {
      copier_.run_beside([&] { copy(due.back()); }, [&] {
        for (std::size_t i = 0; i + 1 < due.size(); ++i) copy(due[i]);
      });
    } else {
      for (Due& d : due) copy(d);
    }
    for (Due& d : due) {
      d.publisher.publish(std::move(d.msg));
      d.sent_through = d.through;
    }
  }

  void on_transition(const ros::MessageEvent<const tla_msgs::Transition>& event) {
    if (!health_.from_owner(event, Owner::kSwitch, "transition")) return;
    const tla_msgs::Transition::ConstPtr msg = event.getMessage();
    if (msg->generation != generation_) {
      health_.count_duplicate();  // of the run before it went back to a checkpoint
      return;
    }
    if (assembly_.holds(msg->total_step)) {
      held_.push_back(msg);
      return;
    }
    learn(*msg);
  }

  void learn(const tla_msgs::Transition& msg) {
    // Training step t's transition is the t-th: one below the count learned is a repeat.
    if (msg.total_step < learner_->stats().transitions) {
      health_.count_duplicate();
      return;
    }
    const std::uint64_t before = learner_->version();
    tla::StepRecord record;
    try {
      record = from_msg(msg);
      learner_->observe(record);
    } catch (const std::exception& e) {
      learner_->count_rejected();
      health_.count_malformed();
      ROS_ERROR("learner: rejected transition (episode %lu step %u total_step %lu): %s",
                static_cast<unsigned long>(msg.episode), msg.step, static_cast<unsigned long>(msg.total_step), e.what());
      return;
    }
    last_transition_version_ = msg.gate_version;
    demand_.learned(msg.episode, static_cast<int>(msg.step), msg.gate != 0);
    // The observations that arrived before the update they wait for.
    if (learner_->version() != before) send_current(demand_.after_update(learner_->version()));
    // Also during the warm-up, which updates nothing: the checkpoint's other parts may be in.
    assembly_.learned(record);
    try_checkpoint();
  }

  void on_sim_part(const ros::MessageEvent<const tla_msgs::SimState>& event) {
    if (!health_.from_owner(event, Owner::kSim, "sim/checkpoint")) return;
    const tla_msgs::SimState& msg = *event.getMessage();
    if (msg.generation != generation_) {
      health_.count_duplicate();
      return;
    }
    assembly_.add_sim_part(msg.total_steps, msg.episodes, std::string(msg.state.begin(), msg.state.end()));
    try_checkpoint();
  }

  // Writes the pending checkpoint once its parts are in, then learns the transitions that waited.
  void try_checkpoint() {
    if (!assembly_.pending()) return;
    const std::size_t episodes = journal_->recorder().episodes().size();
    const auto complete = assembly_.complete(episodes);
    if (!complete) {
      health_.wait_for(assembly_.missing(episodes), Owner::kSim);
      return;
    }
    health_.stop_waiting();
    const std::uint64_t step = complete->step;
    try {
      ROS_INFO("learner: %s",
               journal_->write_checkpoint(step, run_seconds(), complete->sim_state, *learner_, crash_hook_).c_str());
      checkpoint_step_ = step;
    } catch (const std::exception& e) {
      // The run goes on; the previous checkpoint stays the one to resume from.
      ROS_ERROR("learner: could not write the checkpoint at %lu steps: %s", static_cast<unsigned long>(step), e.what());
    }
    assembly_.written();
    while (!held_.empty() && !assembly_.holds(held_.front()->total_step)) {
      const tla_msgs::Transition::ConstPtr next = held_.front();
      held_.pop_front();
      learn(*next);
    }
  }

  double run_seconds() const { return wall_before_ + (ros::SteadyTime::now() - started_).toSec(); }

  // The policies act on an observation with weights current at its weights_version. Most steps
  // repeat an action and need none (Pendulum's TLA: a window of 6 steps, the fast layer mostly
  // closed), so the learner sends a network an update changed only for an observation that may
  // act with it: at once if the learner has made that version, else after the update that makes it.
  void on_observation(const ros::MessageEvent<const tla_msgs::Observation>& event) {
    if (!health_.from_owner(event, Owner::kSim, "observation")) return;
    const tla_msgs::Observation& msg = *event.getMessage();
    if (msg.generation != generation_) return;
    const std::optional<tla::Observation> obs = accepted_observation(msg, config_.state_dim, "learner");
    if (!obs) {
      health_.count_malformed();
      return;
    }
    // The sim sends an observation again after a stall: a network message may have been lost.
    // (The observation an evaluation interrupts comes twice, first not to act on: no repeat.)
    const ObservationKey key{msg.episode, msg.step, static_cast<bool>(msg.act)};
    const bool repeat = last_observation_ == key;
    last_observation_ = key;
    const tla::NetworkUse now = demand_.at_observation(*obs, learner_->version());
    if (!now.any()) return;  // none used here, or sent after the update that makes its version
    if (repeat) health_.count_resent();
    publish_weights(learner_->slow_actor(), learner_->fast_actor(), learner_->gate_network(), learner_->version(),
                    learner_->valid_through(), now, repeat);
  }

  void send_current(const tla::NetworkUse& wanted) {
    if (!wanted.any()) return;
    publish_weights(learner_->slow_actor(), learner_->fast_actor(), learner_->gate_network(), learner_->version(),
                    learner_->valid_through(), wanted, false);
  }

  void on_episode(const ros::MessageEvent<const tla_msgs::EpisodeStats>& event) {
    if (!health_.from_owner(event, Owner::kSim, "episode")) return;
    const tla_msgs::EpisodeStats& msg = *event.getMessage();
    if (msg.generation != generation_ || run_complete_ || !recorded_episodes_.insert(msg.episode).second) {
      health_.count_duplicate();  // sent again by the sim, or of the run before a rewind
      return;
    }
    const std::optional<std::string> evaluated = journal_->add_episode(from_msg(msg), run_seconds(), *learner_);
    if (weights_dir_.empty()) try_checkpoint();
    if (!evaluated) return;
    ROS_INFO("learner: %s", evaluated->c_str());
    if (!weights_dir_.empty()) {
      // Evaluating saved weights: the AUC is the training run's, from its progress.csv.
      tla::EvaluationResult eval = journal_->recorder().last_evaluation();
      eval.auc = tla::run_auc(config_.run_dir);
      const std::string table = tla::format_table({"evaluation of " + weights_dir_}, {eval});
      ROS_INFO("learner: evaluation (%d episodes):\n%s", eval.episodes, table.c_str());
      tla::RunDirectory(config_.run_dir).write_text("evaluation.txt", table);
      end_run_soon();
    } else if (journal_->ended()) {
      const std::string table = journal_->finish(*learner_);
      ROS_INFO("learner: final evaluation (%d episodes):\n%s", journal_->recorder().last_evaluation().episodes,
               table.c_str());
      const tla::LearnerStats& stats = learner_->stats();
      ROS_INFO("learner: %lu training steps in %.1f s (%s); results in %s",
               static_cast<unsigned long>(stats.transitions), run_seconds(),
               tla::format_step_time(stats, run_seconds()).c_str(), config_.run_dir.c_str());
      end_run_soon();
    }
  }

  void end_run_soon() {
    // A restarted learner finds the run complete and leaves it so; the sim ends the launch once
    // the status says so (one process per node), or this node ends the manager (below).
    run_complete_ = true;
    if (weights_dir_.empty()) nh_.setParam("run_complete", true);
    publish_status();
    // End the run a moment later, not inside this callback: the other nodes (the recorder closing
    // its bag) still handle this last episode, in a nodelet manager on the same thread after us.
    // In a manager the process ends at once (below), dropping what its publishers still queue for
    // subscribers in other processes (rostopic, a test): give them a second to drain.
    const double delay = in_manager_ ? 1.0 : 0.2;
    shutdown_timer_ = nh_.createWallTimer(ros::WallDuration(delay), [this](const ros::WallTimerEvent&) { end_run(); }, true);
  }

  // In a nodelet manager the learner ends the manager itself: everything of the run is on disk
  // by now (rows and weights are written as they come, the recorder has closed its bag), and the
  // manager's own teardown of its nodelets at exit crashes in the nodelet library. A node process
  // stays: roslaunch would restart it (respawn); the sim ends the launch.
  void end_run() {
    if (!in_manager_) return;
    ROS_INFO("learner: run complete, ending the nodelet manager");
    std::fflush(stdout);
    std::fflush(stderr);
    std::_Exit(0);
  }

  void on_status_timer(const ros::WallTimerEvent&) { publish_status(); }

  void publish_status() {
    const tla::LearnerStats& stats = learner_->stats();
    const double wall = (ros::SteadyTime::now() - started_).toSec();
    const double rate = (static_cast<double>(stats.updates) - last_updates_) / std::max(1e-9, wall - last_wall_);
    last_updates_ = static_cast<double>(stats.updates);
    last_wall_ = wall;
    tla_msgs::LearnerStatus status;
    status.transitions = stats.transitions;
    status.updates = stats.updates;
    status.rejected = stats.rejected;
    const tla::StoredTransitions stored = learner_->stored();
    status.slow_buffer = stored.slow;
    status.fast_buffer = stored.fast;
    status.gate_buffer = stored.gate;
    status.slow_critic_loss = stats.slow.critic;
    status.slow_actor_loss = stats.slow.actor;
    status.fast_critic_loss = stats.fast.critic;
    status.fast_actor_loss = stats.fast.actor;
    status.gate_loss = stats.gate_loss;
    status.updates_per_second = rate;
    status.slow_version = status.fast_version = status.gate_version = learner_->version();
    status.policy_lag = static_cast<std::int64_t>(learner_->version()) - static_cast<std::int64_t>(last_transition_version_);
    status.checkpoint_step = checkpoint_step_;
    status.generation = generation_;
    status.run_complete = run_complete_;
    publish_shared(status_pub_, status);
    if (weights_dir_.empty() && !run_complete_ && progress_) {
      const tla::RunRecorder& recorder = journal_->recorder();
      const std::optional<double> last_eval =
          recorder.evaluations().empty() ? std::nullopt : std::optional<double>(recorder.last_evaluation().return_mean);
      if (auto line = progress_->update(wall, stats.transitions, stats, last_eval)) {
        ROS_INFO("learner: %s", line->c_str());
      }
    }
  }

  NodeConfig config_;
  NodeHealth health_;
  std::unique_ptr<tla::Learner> learner_;
  tla::CheckpointAssembly assembly_;
  tla::CheckpointStageHook crash_hook_;
  std::deque<tla_msgs::Transition::ConstPtr> held_;  // waiting for the pending checkpoint
  std::set<std::uint64_t> recorded_episodes_;          // ids, so a repeat is recorded once
  std::uint32_t generation_ = 0;
  std::uint64_t checkpoint_step_ = 0;
  bool run_complete_ = false;
  double wall_before_ = 0.0;  // the run's wall seconds at the checkpoint it went on from
  std::optional<tla::ProgressLine> progress_;
  using ObservationKey = std::tuple<std::uint64_t, std::uint32_t, bool>;  // episode, step, act
  std::optional<ObservationKey> last_observation_;
  ros::Publisher resume_pub_;
  ros::Subscriber sim_part_sub_;
  std::unique_ptr<tla::RunJournal> journal_;
  std::string weights_dir_;
  std::uint64_t last_transition_version_ = 0;
  LatestPublisher<tla_msgs::PolicyWeights> slow_pub_, fast_pub_, gate_pub_;  // the latest to each new subscriber
  tla::ValidThrough sent_through_;  // each network's last message stays current through these
  tla::WorkerThread copier_;        // copies one network into its message while this thread copies the rest
  tla::WeightsDemand demand_;
  ros::Publisher status_pub_;
  ros::Subscriber transition_sub_, observation_sub_, episode_sub_;
  ReadyAnnouncement ready_;
  ros::WallTimer status_timer_;
  ros::WallTimer shutdown_timer_;
  ros::NodeHandle nh_;
  bool in_manager_ = false;  // loaded as a nodelet (the process is the manager's)
  ros::SteadyTime started_;  // the clock of LearnerStats.update_seconds
  double last_updates_ = 0.0;
  double last_wall_ = 0.0;
};

}  // namespace tla_ros

#ifdef TLA_NODELET
#include "tla_ros/nodelet.h"
TLA_ROS_EXPORT_NODELET(LearnerNode)
#else
int main(int argc, char** argv) { return tla_ros::run_node<tla_ros::LearnerNode>(argc, argv, "learner"); }
#endif
