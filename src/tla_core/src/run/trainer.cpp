#include "tla_core/run/trainer.h"

#include <chrono>
#include <cstdio>

#include "tla_core/common/archive.h"
#include "tla_core/common/error.h"
#include "tla_core/envs/registry.h"
#include "tla_core/metrics/evaluation.h"
#include "tla_core/run/progress_line.h"
#include "tla_core/run/run_state.h"

namespace tla {

Trainer::Trainer(const TrainConfig& config, const std::string& run_dir)
    : config_(config),
      window_rule_(config.algo),
      recorder_(config.eval_episodes, config.return_range(), run_dir),
      schedule_(run_dir.empty() ? 0 : config.checkpoint_period()) {
  config_.validate();
  auto train_env = make_env(config_.env, config_.env_options());
  auto eval_env = make_env(config_.env, config_.env_options());
  action_dim_ = train_env->action_spec().size();
  learner_ = make_learner(config_);
  switch_ = std::make_unique<TlaSwitch>(make_switch(config_));
  slow_policy_ = make_policy(config_, streams::kSlowPolicy);
  fast_policy_ = make_policy(config_, streams::kFastPolicy);
  gate_policy_ = make_gate(config_);
  sim_ = std::make_unique<SimDriver>(std::move(train_env), std::move(eval_env), config_.sim_config());
  if (!run_dir.empty()) {
    run_dir_ = std::make_unique<RunDirectory>(run_dir);
    run_dir_->write_config(config_.to_yaml());
    checkpoints_ = std::make_unique<CheckpointStore>(run_dir);
  }
}

void Trainer::write_checkpoint(std::uint64_t step, double wall_seconds, const Log& log) {
  const auto started = std::chrono::steady_clock::now();
  ArchiveWriter sim;
  sim_->save(sim);
  const std::string state =
      save_run_state(RunStateHeader{config_.to_yaml(), step, wall_seconds, sim.release()}, *learner_, recorder_);
  recorder_.sync();
  CheckpointStore::StageHook hook;
  if (checkpoint_hook_) hook = [this, step](const char* stage) { checkpoint_hook_(step, stage); };
  checkpoints_->write(step, state, learner_->replay(), hook);
  schedule_.taken(step);
  char line[192];
  std::snprintf(line, sizeof(line), "checkpoint at %llu steps: %s/step_%llu (state %.1f MB) in %.2f s",
                static_cast<unsigned long long>(step), checkpoints_->directory().c_str(),
                static_cast<unsigned long long>(step), static_cast<double>(state.size()) / 1e6,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  log(line);
}

bool Trainer::resume(const Log& log) {
  if (!checkpoints_) throw InvalidInput("resume: the run has no run directory");
  if (resumed_) throw InvalidInput("resume: called twice");
  const std::optional<Checkpoint> checkpoint = checkpoints_->load_latest(log);
  if (!checkpoint) {
    log("resume: no checkpoint in " + checkpoints_->directory() + ", the run starts from the beginning");
    return false;
  }
  const std::string source = checkpoints_->directory() + "/step_" + std::to_string(checkpoint->step) + "/state.bin";
  const RunStateHeader header = restore_run_state(checkpoint->state, source, config_.to_yaml(), *learner_, recorder_);
  const std::uint64_t step = header.step;
  if (step != checkpoint->step) throw InvalidInput(source + ": holds step " + std::to_string(step));
  wall_before_ = header.wall_seconds;
  ArchiveReader sim(header.sim_state, source + " (sim)");
  resumed_events_ = sim_->resume(sim);
  sim.expect_done();
  checkpoints_->restore_replay(*checkpoint, learner_->replay());
  schedule_.taken(step);
  resumed_ = true;
  log("resume: from " + source + " (" + std::to_string(step) + " training steps, " +
      std::to_string(recorder_.evaluations().size()) + " evaluations)");
  return true;
}

void Trainer::load_weights(const std::string& dir) {
  learner_->load(load_network(dir + "/slow.bin"), load_network(dir + "/fast.bin"), load_network(dir + "/gate.bin"));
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
  ProgressLine progress(sim_->total_steps(), config_.steps);

  const auto handle = [&](std::vector<SimEvent> events) {
    for (auto& event : events) {
      if (auto* obs = std::get_if<Observation>(&event)) {
        if (auto record = switch_->complete(*obs)) learner_->observe(*record);
        if (obs->act) to_act = *obs;
        if (checkpoints_ && schedule_.due(*obs)) write_checkpoint(obs->total_steps, run_seconds(), log);
      } else {
        const auto& episode = std::get<EpisodeSummary>(event);
        if (recorder_.add(episode, run_seconds())) {
          const EvaluationResult& eval = recorder_.last_evaluation();
          if (run_dir_) {
            run_dir_->save_weights(learner_->slow_actor(), learner_->fast_actor(), learner_->gate_network(),
                                   "checkpoints/step_" + std::to_string(eval.total_steps));
          }
          char line[256];
          std::snprintf(line, sizeof(line), "evaluation at %llu steps: return %.2f (std %.2f), decisions %.1f, fast steps %.1f",
                        static_cast<unsigned long long>(eval.total_steps), eval.return_mean, eval.return_std,
                        eval.decisions, eval.fast_steps);
          log(line);
        }
      }
    }
  };

  handle(resumed_ ? std::move(resumed_events_) : sim_->start());
  while (!sim_->finished()) {
    handle(sim_->on_action(act(to_act)));
    const std::optional<double> last_eval =
        recorder_.evaluations().empty() ? std::nullopt : std::optional<double>(recorder_.last_evaluation().return_mean);
    if (auto line = progress.update(seconds_since(started), sim_->total_steps(), learner_->stats(), last_eval)) {
      log(*line);
    }
  }
  result.evaluations = recorder_.evaluations();
  result.episodes = recorder_.episodes();
  result.learner = learner_->stats();
  result.wall_seconds = run_seconds();
  if (run_dir_) {
    run_dir_->save_weights(learner_->slow_actor(), learner_->fast_actor(), learner_->gate_network(), "weights");
    if (!result.evaluations.empty()) {
      run_dir_->write_text("final_evaluation.txt",
                           format_table({config_.env + " seed " + std::to_string(config_.seed)}, {result.evaluations.back()}));
    }
  }
  return result;
}

}  // namespace tla
