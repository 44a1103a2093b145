#include "tla_core/run/sim_driver.h"

#include <string>

#include "tla_core/common/archive.h"
#include "tla_core/common/error.h"
#include "tla_core/metrics/evaluation.h"
#include "tla_core/sync/handshake.h"

namespace tla {

SimDriver::SimDriver(std::unique_ptr<Env> train_env, std::unique_ptr<Env> eval_env, const SimConfig& config)
    : train_env_(std::move(train_env)),
      eval_env_(std::move(eval_env)),
      config_(config),
      train_budget_(config.decision_budget, config.budget_penalty),
      eval_budget_(config.decision_budget, config.budget_penalty) {
  if (config.eval_episodes < 1) {
    throw InvalidInput("eval_episodes: expected >= 1, got " + std::to_string(config.eval_episodes));
  }
  if (config.actor_groups < 1 || config.actor_group >= config.actor_groups) {
    throw InvalidInput("actor_group: expected 0.." + std::to_string(config.actor_groups - 1) + ", got " +
                       std::to_string(config.actor_group));
  }
  next_episode_ = total_steps_ = config.actor_group;
}

ActMode SimDriver::train_mode() const {
  return total_steps_ < config_.start_steps ? ActMode::kWarmup : ActMode::kExplore;
}

Observation SimDriver::make_observation(const Vector& state, int step, ActMode mode, std::uint64_t episode) const {
  Observation obs;
  obs.episode = episode;
  obs.step = step;
  obs.state = state;
  obs.mode = mode;
  obs.total_steps = total_steps_;
  obs.weights_version = config_.sync ? expected_version(total_steps_, config_.start_steps) : 0;
  return obs;
}

void SimDriver::publish_current(std::vector<SimEvent>& out) {
  current_.act = true;
  current_.total_steps = total_steps_;
  current_.weights_version =
      config_.sync ? expected_version(total_steps_, config_.start_steps) : 0;
  if (!evaluating_) current_.mode = train_mode();
  out.emplace_back(current_);
}

void SimDriver::begin_train_episode() {
  train_reset_seeded_ = !started_;
  if (started_) train_reset_state_ = train_env_->random_state();
  const Vector state = started_ ? train_env_->reset() : train_env_->reset(config_.seed);
  started_ = true;
  current_ = make_observation(state, 0, train_mode(), next_episode_);
  next_episode_ += config_.actor_groups;
  train_metrics_.reset();
  train_budget_.reset();
  current_.decisions_left = train_budget_.left();
}

void SimDriver::begin_eval_episode(std::vector<SimEvent>& out) {
  const Vector state = eval_done_ == 0 ? eval_env_->reset(config_.seed + 100) : eval_env_->reset();
  current_ = make_observation(state, 0, ActMode::kEval, next_episode_);
  next_episode_ += config_.actor_groups;
  eval_metrics_.reset();
  eval_budget_.reset();
  current_.decisions_left = eval_budget_.left();
  publish_current(out);
}

void SimDriver::begin_evaluation(std::vector<SimEvent>& out) {
  train_current_ = current_;
  evaluating_ = true;
  eval_done_ = 0;
  begin_eval_episode(out);
}

std::vector<SimEvent> SimDriver::start() {
  std::vector<SimEvent> out;
  if (started_) return out;
  begin_train_episode();
  if (evaluates()) {
    begin_evaluation(out);
  } else {
    publish_current(out);
  }
  return out;
}

void SimDriver::save(ArchiveWriter& out) const {
  if (!started_ || finished_ || evaluating_ || current_.step != 0 || !current_.act) {
    throw InvalidInput("checkpoint: the sim is not at the start of a training episode");
  }
  out.tag("sim");
  out.boolean(train_reset_seeded_);
  out.string(train_reset_state_);
  out.u64(current_.episode);
  out.u64(next_episode_);  // past the evaluation's episodes when one ran at this step
  out.u64(total_steps_);
  out.u64(episodes_ended_);
}

std::vector<SimEvent> SimDriver::resume(ArchiveReader& in) {
  if (started_) throw InvalidInput("resume: the sim has started already");
  in.expect("sim");
  const bool seeded = in.boolean();
  const std::string reset_state = in.string();
  const std::uint64_t episode = in.u64();
  const std::uint64_t next_episode = in.u64();
  const std::uint64_t total_steps = in.u64();
  const std::uint64_t episodes_ended = in.u64();
  if (next_episode <= episode) in.fail("sim: the next episode comes before the current one");
  if (!seeded) {
    try {
      train_env_->set_random_state(reset_state);
    } catch (const InvalidInput& e) {
      in.fail(std::string("training env: ") + e.what());
    }
  }
  started_ = !seeded;  // begin_train_episode reseeds for the run's first episode only
  next_episode_ = episode;
  total_steps_ = total_steps;
  episodes_ended_ = episodes_ended;
  begin_train_episode();
  next_episode_ = next_episode;
  std::vector<SimEvent> out;
  publish_current(out);
  return out;
}

std::vector<SimEvent> SimDriver::on_action(const ExecutedAction& action) {
  if (finished_) throw InvalidInput("action: the run has finished");
  // Content first, so a malformed action is reported as such whatever its ids.
  validate_action(action.action, (evaluating_ ? *eval_env_ : *train_env_).action_spec());
  if (action.episode != current_.episode || action.step != current_.step) {
    throw InvalidInput("episode/step: expected episode " + std::to_string(current_.episode) + " step " +
                       std::to_string(current_.step) + ", got episode " + std::to_string(action.episode) +
                       " step " + std::to_string(action.step) + " (stale or out of order)");
  }
  Env& env = evaluating_ ? *eval_env_ : *train_env_;
  StepResult result = env.step(action.action);
  DecisionBudget& budget = evaluating_ ? eval_budget_ : train_budget_;
  budget.apply(action.decision, result);

  std::vector<SimEvent> out;
  EpisodeMetrics& metrics = evaluating_ ? eval_metrics_ : train_metrics_;
  metrics.add_step(action, result.reward);
  const std::uint64_t steps_before = total_steps_;
  if (!evaluating_) total_steps_ += config_.actor_groups;

  Observation next = make_observation(result.observation, current_.step + 1, current_.mode, current_.episode);
  next.reward = result.reward;
  next.terminal = result.terminal;
  next.truncated = result.truncated;
  next.decisions_left = budget.left();
  const bool ended = next.ended();
  // The post-step observation is acted on next unless the episode ended or an evaluation starts.
  // Every eval_frequency training steps: when the count passes a multiple of it (with one group,
  // reaches one).
  const bool eval_due =
      !evaluating_ && evaluates() &&
      ((config_.eval_frequency > 0 && total_steps_ / config_.eval_frequency != steps_before / config_.eval_frequency) ||
       total_steps_ >= config_.total_steps);
  // A group that does not evaluate ends with its last training step.
  const bool group_done = !evaluating_ && !evaluates() && total_steps_ >= config_.total_steps;
  next.act = !ended && !eval_due && !group_done;
  if (!evaluating_) next.mode = train_mode();
  out.emplace_back(next);
  current_ = next;

  if (ended) {
    EpisodeSummary summary = metrics.summary();
    summary.episode = next.episode;
    summary.evaluation = evaluating_;
    summary.total_steps = total_steps_;
    summary.terminal = next.terminal;
    summary.truncated = next.truncated;
    out.emplace_back(summary);
    ++episodes_ended_;
  }

  if (evaluating_) {
    if (!ended) return out;
    ++eval_done_;
    if (eval_done_ < config_.eval_episodes) {
      begin_eval_episode(out);
      return out;
    }
    evaluating_ = false;
    if (ends_run(total_steps_, config_.total_steps)) {
      finished_ = true;
      return out;
    }
    current_ = train_current_;
    publish_current(out);
    return out;
  }

  if (group_done) {
    finished_ = true;
    return out;
  }
  if (ended) begin_train_episode();
  if (eval_due) {
    begin_evaluation(out);
  } else if (ended) {
    publish_current(out);
  }
  return out;
}

}  // namespace tla
