#include "tla_ros/conversions.h"

#include <ros/console.h>

#include <algorithm>
#include <cmath>

#include "tla_core/common/error.h"
#include "tla_core/common/vector_check.h"
#include "tla_core/sync/handshake.h"

namespace tla_ros {

tla::Vector to_vector(const std::vector<float>& values) {
  return Eigen::Map<const tla::Vector>(values.data(), static_cast<Eigen::Index>(values.size()));
}

std::vector<float> to_floats(const tla::Vector& v) { return std::vector<float>(v.data(), v.data() + v.size()); }

tla::Vector checked_vector(const std::vector<float>& values, int expected, const std::string& field) {
  tla::check_values(values.data(), values.size(), expected, field);
  return to_vector(values);
}

tla_msgs::Observation to_msg(const tla::Observation& obs) {
  tla_msgs::Observation msg;
  msg.episode = obs.episode;
  msg.step = static_cast<std::uint32_t>(obs.step);
  msg.state = to_floats(obs.state);
  msg.reward = obs.reward;
  msg.terminal = obs.terminal;
  msg.truncated = obs.truncated;
  msg.decisions_left = obs.decisions_left;
  msg.mode = static_cast<std::uint8_t>(obs.mode);
  msg.act = obs.act;
  msg.total_steps = obs.total_steps;
  msg.weights_version = obs.weights_version;
  return msg;
}

tla::Observation from_msg(const tla_msgs::Observation& msg, int state_dim) {
  if (msg.mode > tla_msgs::Observation::MODE_EVAL) {
    throw tla::InvalidInput("mode: expected 0 (warmup), 1 (explore) or 2 (eval), got " + std::to_string(msg.mode));
  }
  tla::Observation obs;
  obs.episode = msg.episode;
  obs.step = static_cast<int>(msg.step);
  obs.state = checked_vector(msg.state, state_dim, "state");
  obs.reward = msg.reward;
  obs.terminal = msg.terminal;
  obs.truncated = msg.truncated;
  obs.decisions_left = msg.decisions_left;
  obs.mode = static_cast<tla::ActMode>(msg.mode);
  obs.act = msg.act;
  obs.total_steps = msg.total_steps;
  obs.weights_version = msg.weights_version;
  return obs;
}

std::optional<tla::Observation> accepted_observation(const tla_msgs::Observation& msg, int state_dim,
                                                     const char* node) {
  try {
    return from_msg(msg, state_dim);
  } catch (const std::exception& e) {
    ROS_ERROR("%s: rejected observation (episode %lu step %u): %s", node, static_cast<unsigned long>(msg.episode),
              msg.step, e.what());
    return std::nullopt;
  }
}

tla_msgs::Action to_msg(const tla::ExecutedAction& action, std::uint64_t policy_version) {
  tla_msgs::Action msg;
  msg.episode = action.episode;
  msg.step = static_cast<std::uint32_t>(action.step);
  msg.action = to_floats(action.action);
  msg.source = action.fast ? tla_msgs::Action::SOURCE_FAST : tla_msgs::Action::SOURCE_SLOW;
  msg.policy_version = policy_version;
  msg.window_start = action.window_start;
  msg.decision = action.decision;
  msg.repeat = static_cast<std::uint32_t>(action.repeat);
  msg.macs = action.macs;
  return msg;
}

tla::ExecutedAction from_msg(const tla_msgs::Action& msg, int action_dim) {
  tla::ExecutedAction action;
  action.episode = msg.episode;
  action.step = static_cast<int>(msg.step);
  action.action = checked_vector(msg.action, action_dim, "action");
  action.fast = msg.source == tla_msgs::Action::SOURCE_FAST;
  action.window_start = msg.window_start;
  action.decision = msg.decision;
  action.repeat = static_cast<int>(msg.repeat);
  action.macs = msg.macs;
  return action;
}

tla_msgs::Transition to_msg(const tla::StepRecord& record) {
  tla_msgs::Transition msg;
  msg.episode = record.episode;
  msg.step = static_cast<std::uint32_t>(record.step);
  msg.total_step = record.total_step;
  msg.window_start = record.window_start;
  msg.state = to_floats(record.state);
  msg.slow_action = to_floats(record.slow_action);
  msg.fast_action = to_floats(record.fast_action);
  msg.gate = record.gate;
  msg.action = to_floats(record.action);
  msg.reward = record.reward;
  msg.next_state = to_floats(record.next_state);
  msg.terminal = record.terminal;
  msg.truncated = record.truncated;
  return msg;
}

tla::StepRecord from_msg(const tla_msgs::Transition& msg) {
  tla::StepRecord record;
  record.episode = msg.episode;
  record.step = static_cast<int>(msg.step);
  record.total_step = msg.total_step;
  record.window_start = msg.window_start;
  record.state = to_vector(msg.state);
  record.slow_action = to_vector(msg.slow_action);
  record.fast_action = to_vector(msg.fast_action);
  record.gate = msg.gate;
  record.action = to_vector(msg.action);
  record.reward = msg.reward;
  record.next_state = to_vector(msg.next_state);
  record.terminal = msg.terminal;
  record.truncated = msg.truncated;
  return record;
}

tla_msgs::EpisodeStats to_msg(const tla::EpisodeSummary& s) {
  tla_msgs::EpisodeStats msg;
  msg.episode = s.episode;
  msg.evaluation = s.evaluation;
  msg.total_steps = s.total_steps;
  msg.episode_return = s.episode_return;
  msg.length = static_cast<std::uint32_t>(s.length);
  msg.decisions = static_cast<std::uint32_t>(s.decisions);
  msg.slow_steps = static_cast<std::uint32_t>(s.slow_steps);
  msg.fast_steps = static_cast<std::uint32_t>(s.fast_steps);
  msg.action_repetition = s.action_repetition;
  msg.jerk = s.jerk;
  msg.macs = s.macs;
  msg.terminal = s.terminal;
  msg.truncated = s.truncated;
  msg.deadline_misses = static_cast<std::uint32_t>(s.deadline_misses);
  return msg;
}

tla::EpisodeSummary from_msg(const tla_msgs::EpisodeStats& msg) {
  tla::EpisodeSummary s;
  s.episode = msg.episode;
  s.evaluation = msg.evaluation;
  s.total_steps = msg.total_steps;
  s.episode_return = msg.episode_return;
  s.length = static_cast<int>(msg.length);
  s.decisions = static_cast<int>(msg.decisions);
  s.slow_steps = static_cast<int>(msg.slow_steps);
  s.fast_steps = static_cast<int>(msg.fast_steps);
  s.action_repetition = msg.action_repetition;
  s.jerk = msg.jerk;
  s.macs = msg.macs;
  s.terminal = msg.terminal;
  s.truncated = msg.truncated;
  s.deadline_misses = static_cast<int>(msg.deadline_misses);
  return s;
}

tla_msgs::PolicyWeights to_msg(const tla::Mlp& network, const std::string& agent, std::uint64_t version,
                               std::uint64_t valid_through) {
  tla_msgs::PolicyWeights msg;
  msg.agent = agent;
  msg.version = version;
  msg.valid_through = valid_through;
  msg.layer_sizes.assign(network.layer_sizes().begin(), network.layer_sizes().end());
  msg.output = tla::to_string(network.output_activation());
  msg.output_scale = network.output_scale();
  msg.parameters = network.parameters();
  return msg;
}

std::uint64_t current_through(const tla_msgs::PolicyWeights& msg) {
  return tla::current_through(msg.version, msg.valid_through);
}

namespace {

void check_layer_sizes(const tla_msgs::PolicyWeights& msg, const tla::Mlp& network) {
  const std::vector<int> sizes(msg.layer_sizes.begin(), msg.layer_sizes.end());
  if (sizes != network.layer_sizes()) {
    throw tla::InvalidInput("layer_sizes: expected " + tla::layer_sizes_text(network.layer_sizes()) + " for agent '" +
                            msg.agent + "'");
  }
}

}  // namespace

void check_weights(const tla_msgs::PolicyWeights& msg, const tla::Mlp& network) {
  check_layer_sizes(msg, network);
  network.check_parameters(msg.parameters.data(), msg.parameters.size());
}

void load_weights(const tla_msgs::PolicyWeights& msg, tla::Mlp& network) {
  check_layer_sizes(msg, network);
  network.set_parameters(msg.parameters.data(), msg.parameters.size());
}

tla_msgs::LearnerStatus to_msg(const tla::LearnerRun& run, std::uint32_t generation, double updates_per_second) {
  const tla::LearnerStats stats = run.stats();
  tla_msgs::LearnerStatus status;
  status.transitions = stats.transitions;
  status.updates = stats.updates;
  status.rejected = stats.rejected;
  const tla::StoredTransitions stored = run.stored();
  status.slow_buffer = stored.slow;
  status.fast_buffer = stored.fast;
  status.gate_buffer = stored.gate;
  status.slow_critic_loss = stats.slow.critic;
  status.slow_actor_loss = stats.slow.actor;
  status.fast_critic_loss = stats.fast.critic;
  status.fast_actor_loss = stats.fast.actor;
  status.gate_loss = stats.gate_loss;
  status.updates_per_second = updates_per_second;
  status.slow_version = status.fast_version = status.gate_version = run.version();
  status.policy_lag = static_cast<std::int64_t>(run.version()) - static_cast<std::int64_t>(run.last_gate_version());
  status.checkpoint_step = run.checkpoint_step();
  status.generation = generation;
  status.run_complete = run.complete();
  if (const std::optional<tla::AsyncStats> async = run.async_stats()) {
    status.asynchronous = true;
    status.update_to_data = async->update_to_data;
    status.policy_lag_mean = async->lag.mean();
    status.policy_lag_max = async->lag.max();
    status.policy_lag = async->lag.count() > 0 ? static_cast<std::int64_t>(async->lag.max()) : 0;
    status.policy_lag_histogram = async->lag.summary();
    status.dropped = async->dropped;
  }
  status.deadline_misses = run.deadline_misses();
  return status;
}

}  // namespace tla_ros
