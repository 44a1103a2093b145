#include "tla_core/run/trainer.h"

#include <array>
#include <chrono>
#include <cstdio>
#include <string_view>

#include "tla_core/common/archive.h"
#include "tla_core/common/error.h"
#include "tla_core/metrics/evaluation.h"
#include "tla_core/run/control_clock.h"
#include "tla_core/run/progress_line.h"
#include "tla_core/run/run_state.h"

namespace tla {

namespace {

// Checked before the run directory is touched: a bad config must not replace a run's files.
const TrainConfig& validated(const TrainConfig& config) {
  config.validate();
  return config;
}

}  // namespace

Trainer::Trainer(const TrainConfig& config, const std::string& run_dir)
    : config_(validated(config)),
      window_rule_(config.algo),
      journal_(config_, run_dir),
      schedule_(run_dir.empty() ? 0 : config.checkpoint_period()) {
  learner_ = make_learner(config_);
  switch_ = std::make_unique<TlaSwitch>(make_switch(config_));
  slow_policy_ = make_policy(config_, streams::kSlowPolicy);
  fast_policy_ = make_policy(config_, streams::kFastPolicy);
  gate_policy_ = make_gate(config_);
  sim_ = make_sim_driver(config_);
  action_dim_ = sim_->train_env().action_spec().size();
}

void Trainer::write_checkpoint(std::uint64_t step, double wall_seconds, const Log& log) {
  ArchiveWriter sim;
  sim_->save(sim);
  const std::string sim_state = sim.release();
  std::string line;
  const auto write = [&](Learner& learner) {
    line = journal_.write_checkpoint(step, wall_seconds, sim_state, learner, OpenEpisodes::kRefused, checkpoint_hook_);
  };
  // The asynchronous learner is its thread's: the thread writes it, parked with every step stored.
  if (async_) {
    async_->run_parked(write);
  } else {
    write(*learner_);
  }
  log(line);
  schedule_.taken(step);
}

bool Trainer::resume(const Log& log) {
  if (!journal_.writes()) throw InvalidInput("resume: the run has no run directory");
  if (resumed_) throw InvalidInput("resume: called twice");
  const std::optional<RunStateHeader> header = journal_.resume(*learner_, log);
  if (!header) {
    log("resume: no checkpoint in " + journal_.checkpoint_directory() + ", the run starts from the beginning");
    return false;
  }
  const std::string source = journal_.checkpoint_state_path(header->step);
  wall_before_ = header->wall_seconds;
  ArchiveReader sim(header->sim_state, source + " (sim)");
  resumed_events_ = sim_->resume(sim);
  sim.expect_done();
  schedule_.taken(header->step);
  resumed_ = true;
  log("resume: from " + source + " (" + std::to_string(header->step) + " training steps, " +
      std::to_string(journal_.recorder().evaluations().size()) + " evaluations)");
  return true;
}

void Trainer::load_weights(const std::string& dir) {
  tla::load_weights(*learner_, dir);
}

ExecutedAction Trainer::act(const Observation& obs) {
  if (switch_->window_due(obs)) {
    Vector held_action;
    switch (window_rule_.held_action()) {
      case HeldAction::kFastPolicy:
        held_action = fast_policy_->act(fast_actor(), obs);
        break;
      case HeldAction::kSlowPolicy:
        held_action = slow_policy_->act(slow_actor(), obs);
        break;
      case HeldAction::kZeros:
        held_action = Vector::Zero(action_dim_);
        break;
    }
    window_rule_.begin(*switch_, *gate_policy_, gate_network(), obs, held_action);
  }
  if (switch_->fast_active(obs)) {
    const Vector fast_action = fast_policy_->act(fast_actor(), obs);
    return switch_->execute(obs, &fast_action);
  }
  return switch_->execute(obs, nullptr);
}

TrainResult Trainer::run(const Log& log) {
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  const auto seconds_since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };
  const auto run_seconds = [&] { return wall_before_ + seconds_since(started); };
  TrainResult result;
  Observation to_act;
  ProgressLine progress(sim_->total_steps(), config_.steps, learner_->stats());

  std::optional<ControlClock> clock;
  if (!config_.sync) {
    async_ = std::make_unique<AsyncLearner>(*learner_, UpdateBudget(config_.updates_per_step, config_.start_steps));
    networks_ = async_->latest();
    clock.emplace(config_.steps_per_second(sim_->train_env().dt()), config_.time_scale);
  }
  const auto handle = [&](std::vector<SimEvent> events) {
    for (auto& event : events) {
      if (auto* obs = std::get_if<Observation>(&event)) {
        if (auto record = switch_->complete(*obs)) {
          if (async_) {
            async_->push(*record, networks_->version);
          } else {
            learner_->observe(*record);
          }
        }
        if (obs->act) to_act = *obs;
        if (journal_.writes() && schedule_.due(*obs)) write_checkpoint(obs->total_steps, run_seconds(), log);
      } else {
        const auto& episode = std::get<EpisodeSummary>(event);
        if (auto line = journal_.add_episode(episode, run_seconds(), slow_actor(), fast_actor(), gate_network())) {
          log(*line);
        }
      }
    }
  };

  handle(resumed_ ? std::move(resumed_events_) : sim_->start());
  while (!sim_->finished()) {
    if (async_) {
      if (async_->failed()) break;  // finish() below says why
      // Training steps keep the clock and take up the newest weights; an evaluation runs as fast
      // as the actor can, with the weights of the training step it interrupted.
      if (to_act.mode != ActMode::kEval) {
        networks_ = async_->latest();
        clock->wait_for_tick();
      }
    }
    const ExecutedAction action = act(to_act);
    if (step_hook_) step_hook_(to_act, action, sim_->acting_env());
    handle(sim_->on_action(action));
    const std::optional<double> last_eval =
        journal_.recorder().evaluations().empty()
            ? std::nullopt
            : std::optional<double>(journal_.recorder().last_evaluation().return_mean);
    // The learner's counts as the actor may read them: in the asynchronous mode, its last copy.
    const LearnerStats& stats = async_ ? networks_->stats : learner_->stats();
    if (auto line = progress.update(seconds_since(started), sim_->total_steps(), stats, last_eval)) {
      log(*line);
    }
  }
  if (async_) {
    result.deadline_misses = clock->missed();
    result.async = async_->finish();
    log("async: " + std::to_string(result.async->updates) + " updates, " + std::to_string(result.async->update_to_data) +
        " per step (limit " + std::to_string(config_.updates_per_step) + "); policy lag " +
        result.async->lag.summary() + "; " + std::to_string(result.deadline_misses) + " deadline misses, " +
        std::to_string(result.async->dropped) + " steps dropped");
  }
  result.evaluations = journal_.recorder().evaluations();
  result.episodes = journal_.recorder().episodes();
  result.learner = learner_->stats();
  result.wall_seconds = run_seconds();
  // The weights saved are those the final evaluation acted with.
  journal_.finish(slow_actor(), fast_actor(), gate_network());
  async_.reset();
  return result;
}

namespace {

// What an evaluation of fixed weights sets: no training steps, no clock, one actor group, a
// replay buffer of one. An override of one of these keys would be silently replaced.
constexpr std::array<std::string_view, 6> kEvaluationOnly{"steps=0",       "sync=true",
                                                          "actor_groups=1", "actor_group=0",
                                                          "parallel_updates=false", "replay_capacity=1"};

void reject_evaluation_only_keys(const std::vector<std::string>& overrides) {
  for (const std::string& assignment : overrides) {
    const std::string key = override_key(assignment);
    for (const std::string_view fixed : kEvaluationOnly) {
      if (override_key(std::string(fixed)) != key) continue;
      throw InvalidInput("override '" + assignment + "': an evaluation of saved weights sets " + key +
                         " itself (no training steps, one process, one actor group); evaluation keys such as "
                         "eval_episodes may be overridden");
    }
  }
}

// A config that evaluates fixed weights once, in this process.
TrainConfig evaluation_only(TrainConfig config) {
  for (const std::string_view assignment : kEvaluationOnly) config.apply_override(std::string(assignment));
  return config;
}

}  // namespace

TrainResult evaluate_saved_weights(const std::string& run_dir, const std::vector<std::string>& overrides,
                                   const std::string& weights_dir) {
  reject_evaluation_only_keys(overrides);
  Trainer trainer(evaluation_only(resolve_config(run_dir + "/config.yaml", overrides)), "");
  trainer.load_weights(weights_dir.empty() ? run_dir + "/weights" : weights_dir);
  return trainer.run([](const std::string&) {});
}

std::vector<EpisodeSummary> evaluate_networks(const TrainConfig& config, const Mlp& slow, const Mlp& fast,
                                              const Mlp& gate) {
  Trainer trainer(evaluation_only(config), "");
  trainer.load_weights(slow, fast, gate);
  return trainer.run([](const std::string&) {}).episodes;
}

}  // namespace tla
