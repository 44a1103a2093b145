// switch: the gate between the layers. At a window start it takes the slow action, evaluates
// the gate (epsilon-greedy DQN over state and slow action) and holds both for the window;
// at every step it publishes /tla/gate, then the executed /tla/action (the held slow action, or
// the fast action while the gate is open). For TempoRL it is the repetition controller: when a
// repetition has run out, its /tla/gate asks the fast policy for an action, and its gate network
// then chooses how many steps to hold it. When the post-step observation arrives it publishes
// the step's /tla/transition for the learner. An observation it has answered already (the sim
// sends it again after a stall) gets the same gate state, action and transition again.
// In the asynchronous mode the sim applies the held action to a step whose action missed its
// deadline (the next observation's held_action): the switch ends that step with it (a window
// not begun yet begins holding it, closed), and the step's transition carries it as executed.
#include <tla_msgs/Action.h>
#include <tla_msgs/GateState.h>
#include <tla_msgs/Observation.h>
#include <tla_msgs/Transition.h>

#include <optional>
#include <utility>

#include "tla_core/agents/gate_policy.h"
#include "tla_core/run/components.h"
#include "tla_core/tla/switch.h"
#include "tla_core/tla/window_rule.h"
#include "tla_ros/conversions.h"
#include "tla_ros/generation.h"
#include "tla_ros/node_config.h"
#include "tla_ros/node_health.h"
#include "tla_ros/pending_by_step.h"
#include "tla_ros/queues.h"
#include "tla_ros/weights_cache.h"

namespace tla_ros {

class SwitchNode {
 public:
  SwitchNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh)
      : config_(load_node_config(nh)),
        health_(nh, "switch"),
        gate_policy_(tla::make_gate(config_.train)),
        window_rule_(config_.train.algo),
        layers_(tla::layers_of(config_.train.algo)),
        repeats_(tla::gate_chooses_repeat(config_.train.algo)),
        zeros_(tla::Vector::Zero(config_.action_dim)),
        switch_(tla::make_switch(config_.train)),
        weights_(nh, "weights/gate", gate_shape(config_), health_, [this] { advance(); }) {
    action_pub_ = nh.advertise<tla_msgs::Action>("action", kPerStepQueue);
    gate_pub_ = nh.advertise<tla_msgs::GateState>("gate", kPerStepQueue);
    transition_pub_ = nh.advertise<tla_msgs::Transition>("transition", kPerStepQueue);
    slow_sub_ = nh.subscribe("slow/action", kActionSubscriberQueue, &SwitchNode::on_slow_action, this, ros::TransportHints().tcpNoDelay());
    fast_sub_ = nh.subscribe("fast/action", kActionSubscriberQueue, &SwitchNode::on_fast_action, this, ros::TransportHints().tcpNoDelay());
    // Transitions must not be lost: wait for the learner before taking observations. A timer, not
    // a loop: in a nodelet manager the learner may only be loaded after this constructor returns.
    bool wait_for_learner = true;
    private_nh.param("wait_for_learner", wait_for_learner, true);
    if (wait_for_learner) {
      wait_timer_ = nh.createWallTimer(ros::WallDuration(0.05), [this, nh, private_nh](const ros::WallTimerEvent&) mutable {
        if (transition_pub_.getNumSubscribers() == 0) {
          ROS_INFO_THROTTLE(5.0, "switch: waiting for the learner to subscribe to %s", transition_pub_.getTopic().c_str());
          return;
        }
        wait_timer_.stop();
        subscribe_observations(nh, private_nh);
      });
    } else {
      subscribe_observations(nh, private_nh);
    }
    if (repeats_) {
      ROS_INFO("switch: %s repetition controller, repeats 1..%d, epsilon %.2f", tla::to_string(config_.train.algo).c_str(),
               config_.train.repeat_limit(), config_.train.gate_epsilon);
    } else {
      ROS_INFO("switch: %s, slow period %d, gate epsilon %.2f", tla::to_string(config_.train.algo).c_str(), config_.train.slow_period,
               config_.train.gate_epsilon);
    }
  }

 private:
  void subscribe_observations(ros::NodeHandle& nh, const ros::NodeHandle& private_nh) {
    obs_sub_ = nh.subscribe("observation", kPerStepSubscriberQueue, &SwitchNode::on_observation, this, ros::TransportHints().tcpNoDelay());
    ready_ = ReadyAnnouncement(nh, private_nh);
  }

  void on_observation(const ros::MessageEvent<const tla_msgs::Observation>& event) {
    if (!health_.from_owner(event, Owner::kSim, "observation")) return;
    const tla_msgs::Observation& msg = *event.getMessage();
    const bool current = generation_.admit(msg.generation, health_, [this] {
      // The run went back to a checkpoint, at an episode's start: no window or step is open.
      switch_ = tla::make_switch(config_.train);
      gate_policy_ = tla::make_gate(config_.train);  // its random stream starts over
      current_.reset();
      last_transition_.reset();
      executed_.reset();
      last_seen_.reset();
    });
    if (!current) return;
    const StepKey key{msg.episode, msg.step};
    // The sim publishes the observation an evaluation interrupts twice: first not to act on (it
    // completes the last step's transition), then, after the evaluation, to act on. Only the same
    // message again is a repeat.
    if (last_seen_ && last_seen_->first == key && last_seen_->second == msg.act) {
      answer_again(key, msg.act);
      return;
    }
    last_seen_ = std::make_pair(key, static_cast<bool>(msg.act));
    std::optional<tla::Observation> accepted = accepted_observation(msg, config_.state_dim, "switch");
    if (!accepted) {
      health_.count_malformed();
      return;
    }
    tla::Observation& obs = *accepted;
    tla::Vector held;
    if (!msg.held_action.empty()) {
      try {
        held = checked_vector(msg.held_action, config_.action_dim, "held_action");
      } catch (const std::exception& e) {
        health_.count_malformed();
        ROS_ERROR("switch: rejected observation (episode %lu step %u): %s", static_cast<unsigned long>(msg.episode),
                  msg.step, e.what());
        return;
      }
      if (current_ && current_->episode == obs.episode && current_->step + 1 == obs.step) end_with_held(held);
    }
    if (auto record = switch_.complete(obs)) {
      if (held.size() > 0) record->action = held;
      tla_msgs::Transition transition = to_msg(*record);
      transition.gate_version = weights_.version();
      transition.generation = generation_.current();
      last_transition_ = std::make_pair(key, transition);
      publish_shared(transition_pub_, transition);
    }
    if (!obs.act) return;
    current_ = std::move(obs);
    gate_published_ = false;
    window_begun_ = false;
    advance();
  }

  // The sim applied the held action at the current step (its deadline passed first): the step
  // ends with it, and what comes late for it is left to expire.
  void end_with_held(const tla::Vector& held) {
    const tla::Observation& obs = *current_;
    const StepKey key{obs.episode, static_cast<std::uint32_t>(obs.step)};
    if (switch_.window_due(obs) && !window_begun_) {
      if (repeats_) {
        switch_.begin_window(obs, held, false, 1);
      } else {
        switch_.begin_window(obs, held, false);
      }
    }
    if (!switch_.has_window(obs)) {
      current_.reset();
      return;
    }
    const tla::ExecutedAction executed = switch_.execute(obs, switch_.fast_active(obs) ? &held : nullptr);
    executed_ = Executed{key, last_gate_, to_msg(executed, weights_.version())};
    health_.stop_waiting();
    current_.reset();
  }

  // A repeat of the observation handled last: the same answers again (the transition it
  // completed, the gate state and the action of its step), or, for the step in progress, the gate
  // state the fast policy may have missed.
  void answer_again(const StepKey& key, bool act) {
    health_.count_resent();
    if (last_transition_ && last_transition_->first == key) publish_shared(transition_pub_, last_transition_->second);
    if (!act) return;
    if (executed_ && executed_->key == key) {
      publish_shared(gate_pub_, executed_->gate);
      publish_shared(action_pub_, executed_->action);
    } else if (current_ && gate_published_) {
      publish_shared(gate_pub_, last_gate_);
    }
  }

  void on_slow_action(const ros::MessageEvent<const tla_msgs::Action>& event) {
    if (!health_.from_owner(event, Owner::kSlowPolicy, "slow/action")) return;
    store_action(*event.getMessage(), "slow action", slow_actions_);
  }
  void on_fast_action(const ros::MessageEvent<const tla_msgs::Action>& event) {
    if (!health_.from_owner(event, Owner::kFastPolicy, "fast/action")) return;
    store_action(*event.getMessage(), "fast action", fast_actions_);
  }

  void store_action(const tla_msgs::Action& msg, const char* what, PendingByStep<tla::Vector>& store) {
    try {
      store.put({msg.episode, msg.step}, checked_vector(msg.action, config_.action_dim, what));
    } catch (const std::exception& e) {
      health_.count_malformed();
      ROS_ERROR("switch: rejected %s (episode %lu step %u): %s", what, static_cast<unsigned long>(msg.episode),
                msg.step, e.what());
      return;
    }
    advance();
  }

  // Moves the current step as far as the inputs that have arrived allow.
  void advance() {
    if (!current_) return;
    const tla::Observation& obs = *current_;
    const StepKey key{obs.episode, static_cast<std::uint32_t>(obs.step)};
    if (repeats_) {
      advance_repetition(obs, key);
      return;
    }
    if (!gate_published_) {
      tla::GateChoice choice;
      const bool window_start = switch_.window_due(obs);
      if (window_start) {
        const tla::Vector* held = held_action(obs, key);
        if (held == nullptr) return;
        if (layers_.gate && obs.mode != tla::ActMode::kWarmup &&
            !weights_.ready_for(generation_.current(), obs.weights_version)) {
          health_.wait_for("gate weights current at version " + std::to_string(obs.weights_version), Owner::kLearner);
          return;
        }
        choice = window_rule_.begin(switch_, *gate_policy_, weights_.network(), obs, *held);
        window_begun_ = true;
        forget_held_action(key);
      } else if (!switch_.has_window(obs)) {
        ROS_ERROR_THROTTLE(1.0, "switch: episode %lu step %u has no slow window (missed window start); skipping",
                           static_cast<unsigned long>(obs.episode), obs.step);
        current_.reset();
        return;
      }
      publish_gate(obs, window_start, switch_.fast_active(obs), choice);
      gate_published_ = true;
    }
    tla::ExecutedAction executed;
    if (switch_.fast_active(obs)) {
      const tla::Vector* fast = fast_actions_.find(key);
      if (fast == nullptr) {
        health_.wait_for(step_text("the fast action", obs), Owner::kFastPolicy);
        return;
      }
      executed = switch_.execute(obs, fast);
      fast_actions_.erase(key);
    } else {
      executed = switch_.execute(obs, nullptr);
    }
    publish_action(key, executed);
  }

  void publish_action(const StepKey& key, const tla::ExecutedAction& executed) {
    health_.stop_waiting();
    const tla_msgs::Action msg = to_msg(executed, weights_.version());
    executed_ = Executed{key, last_gate_, msg};
    publish_shared(action_pub_, msg);
    current_.reset();
  }

  // The action the window starting at this step holds (tla/window_rule.h), or null, waiting
  // for it, until its policy's message has come.
  const tla::Vector* held_action(const tla::Observation& obs, const StepKey& key) {
    switch (window_rule_.held_action()) {
      case tla::HeldAction::kZeros:
        return &zeros_;
      case tla::HeldAction::kSlowPolicy:
        if (const tla::Vector* slow = slow_actions_.find(key)) return slow;
        health_.wait_for(step_text("the slow action", obs), Owner::kSlowPolicy);
        return nullptr;
      case tla::HeldAction::kFastPolicy:
        if (const tla::Vector* fast = fast_actions_.find(key)) return fast;
        health_.wait_for(step_text("the fast action", obs), Owner::kFastPolicy);
        return nullptr;
    }
    return nullptr;
  }
  // Once the window has begun (a TLA window's fast action, if it opens, is still to come).
  void forget_held_action(const StepKey& key) {
    if (window_rule_.held_action() == tla::HeldAction::kSlowPolicy) slow_actions_.erase(key);
    if (window_rule_.held_action() == tla::HeldAction::kFastPolicy) fast_actions_.erase(key);
  }

  static std::string step_text(const char* what, const tla::Observation& obs) {
    return std::string(what) + " of episode " + std::to_string(obs.episode) + " step " + std::to_string(obs.step);
  }

  // TempoRL: at a repetition's start the gate asks the fast policy for the action, then chooses
  // how long to hold it; inside a repetition the held action is executed.
  void advance_repetition(const tla::Observation& obs, const StepKey& key) {
    const bool window_start = switch_.window_due(obs);
    if (!gate_published_) {
      publish_gate(obs, window_start, window_start, tla::GateChoice());
      gate_published_ = true;
    }
    if (window_start) {
      const tla::Vector* held = held_action(obs, key);
      if (held == nullptr) return;
      if (obs.mode != tla::ActMode::kWarmup && !weights_.ready_for(generation_.current(), obs.weights_version)) {
        health_.wait_for("repeat weights current at version " + std::to_string(obs.weights_version), Owner::kLearner);
        return;
      }
      window_rule_.begin(switch_, *gate_policy_, weights_.network(), obs, *held);
      window_begun_ = true;
      forget_held_action(key);
    }
    publish_action(key, switch_.execute(obs, nullptr));
  }

  void publish_gate(const tla::Observation& obs, bool window_start, bool fast_active, const tla::GateChoice& choice) {
    tla_msgs::GateState gate;
    gate.episode = obs.episode;
    gate.step = static_cast<std::uint32_t>(obs.step);
    gate.fast_active = fast_active;
    gate.window_start = window_start;
    gate.q_values = to_floats(choice.q_values);
    gate.explored = choice.explored;
    const tla::EpisodeCounts counts = switch_.counts(obs);
    gate.decisions = static_cast<std::uint32_t>(counts.decisions);
    gate.slow_steps = static_cast<std::uint32_t>(counts.slow_steps);
    gate.fast_steps = static_cast<std::uint32_t>(counts.fast_steps);
    gate.policy_version = weights_.version();
    last_gate_ = gate;
    publish_shared(gate_pub_, gate);
  }

  NodeConfig config_;
  NodeHealth health_;
  std::unique_ptr<tla::GateChooser> gate_policy_;
  tla::WindowRule window_rule_;
  tla::Layers layers_;
  bool repeats_;
  const tla::Vector zeros_;  // the window's action without a slow layer (TD3)
  tla::TlaSwitch switch_;
  WeightsCache weights_;
  Generation generation_;
  std::optional<tla::Observation> current_;
  bool gate_published_ = false;
  bool window_begun_ = false;  // at the current step
  tla_msgs::GateState last_gate_;  // the current step's, once published
  // The answers to the last step executed and the last transition sent, for a repeat.
  struct Executed {
    StepKey key;
    tla_msgs::GateState gate;
    tla_msgs::Action action;
  };
  std::optional<Executed> executed_;
  std::optional<std::pair<StepKey, tla_msgs::Transition>> last_transition_;
  std::optional<std::pair<StepKey, bool>> last_seen_;  // the last observation's step and act flag
  PendingByStep<tla::Vector> slow_actions_;
  PendingByStep<tla::Vector> fast_actions_;
  ros::Publisher action_pub_, gate_pub_, transition_pub_;
  ros::Subscriber obs_sub_, slow_sub_, fast_sub_;
  ros::WallTimer wait_timer_;
  ReadyAnnouncement ready_;
};

}  // namespace tla_ros

#ifdef TLA_NODELET
#include "tla_ros/nodelet.h"
TLA_ROS_EXPORT_NODELET(SwitchNode)
#else
int main(int argc, char** argv) { return tla_ros::run_node<tla_ros::SwitchNode>(argc, argv, "switch"); }
#endif
