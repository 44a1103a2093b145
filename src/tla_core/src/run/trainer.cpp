#include "tla_core/run/trainer.h"

#include <chrono>
#include <cstdio>

#include "tla_core/common/archive.h"
#include "tla_core/common/error.h"
#include "tla_core/metrics/evaluation.h"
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
  log(journal_.write_checkpoint(step, wall_seconds, sim.release(), *learner_, checkpoint_hook_));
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
        held_action = fast_policy_->act(learner_->fast_actor(), obs);
        break;
      case HeldAction::kSlowPolicy:
        held_action = slow_policy_->act(learner_->slow_actor(), obs);
        break;
      case HeldAction::kZeros:
        held_action = Vector::Zero(action_dim_);
        break;
    }
    window_rule_.begin(*switch_, *gate_policy_, learner_->gate_network(), obs, held_action);
  }
  if (switch_->fast_active(obs)) {
    const Vector fast_action = fast_policy_->act(learner_->fast_actor(), obs);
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

  const auto handle = [&](std::vector<SimEvent> events) {
    for (auto& event : events) {
      if (auto* obs = std::get_if<Observation>(&event)) {
        if (auto record = switch_->complete(*obs)) learner_->observe(*record);
        if (obs->act) to_act = *obs;
        if (journal_.writes() && schedule_.due(*obs)) write_checkpoint(obs->total_steps, run_seconds(), log);
      } else {
        const auto& episode = std::get<EpisodeSummary>(event);
        if (auto line = journal_.add_episode(episode, run_seconds(), *learner_)) log(*line);
      }
    }
  };

  handle(resumed_ ? std::move(resumed_events_) : sim_->start());
  while (!sim_->finished()) {
    handle(sim_->on_action(act(to_act)));
    const std::optional<double> last_eval =
        journal_.recorder().evaluations().empty()
            ? std::nullopt
            : std::optional<double>(journal_.recorder().last_evaluation().return_mean);
    if (auto line = progress.update(seconds_since(started), sim_->total_steps(), learner_->stats(), last_eval)) {
      log(*line);
    }
  }
  result.evaluations = journal_.recorder().evaluations();
  result.episodes = journal_.recorder().episodes();
  result.learner = learner_->stats();
  result.wall_seconds = run_seconds();
  journal_.finish(*learner_);
  return result;
}

}  // namespace tla
