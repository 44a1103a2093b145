#include "tla_core/run/trainer.h"

#include <chrono>
#include <cstdio>

#include "tla_core/envs/registry.h"
#include "tla_core/metrics/evaluation.h"

namespace tla {

GateChoice choose_gate(Algorithm algorithm, GateChooser& gate_policy, const Mlp& gate, const Observation& obs,
                       const Vector& held_action) {
  if (layers_of(algorithm).gate) return gate_policy.choose(gate, obs.state, held_action, obs.mode);
  GateChoice fixed;
  fixed.open = fixed_gate(algorithm);
  fixed.choice = fixed.open ? 1 : 0;
  return fixed;
}

void begin_window(Algorithm algorithm, TlaSwitch& tla_switch, const Observation& obs, const Vector& held_action,
                  const GateChoice& gate) {
  if (gate_chooses_repeat(algorithm)) {
    tla_switch.begin_window(obs, held_action, false, gate.choice + 1);
  } else {
    tla_switch.begin_window(obs, held_action, gate.open);
  }
}

Trainer::Trainer(const TrainConfig& config, const std::string& run_dir) : config_(config) {
  config_.validate();
  auto train_env = make_env(config_.env);
  auto eval_env = make_env(config_.env);
  algorithm_ = algorithm_from_string(config_.algo);
  layers_ = layers_of(algorithm_);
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
  }
}

void Trainer::load_weights(const std::string& dir) {
  learner_->load(load_network(dir + "/slow.bin"), load_network(dir + "/fast.bin"), load_network(dir + "/gate.bin"));
}

ExecutedAction Trainer::act(const Observation& obs) {
  if (switch_->window_due(obs)) {
    // TempoRL holds the fast policy's action. Without a slow layer (TD3) the window holds zeros:
    // they anchor nothing, no penalty applies.
    Vector held_action;
    if (gate_chooses_repeat(algorithm_)) {
      held_action = fast_policy_->act(learner_->fast_actor(), obs.state, obs.mode);
    } else if (layers_.slow) {
      held_action = slow_policy_->act(learner_->slow_actor(), obs.state, obs.mode);
    } else {
      held_action = Vector::Zero(action_dim_);
    }
    const GateChoice gate = choose_gate(algorithm_, *gate_policy_, learner_->gate_network(), obs, held_action);
    begin_window(algorithm_, *switch_, obs, held_action, gate);
  }
  if (switch_->fast_active(obs)) {
    const Vector fast_action = fast_policy_->act(learner_->fast_actor(), obs.state, obs.mode);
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
  TrainResult result;
  EvaluationCollector evaluations(config_.eval_episodes, config_.return_range());
  Observation to_act;
  auto last_report = started;
  LearnerStats reported;  // the learner's at the last progress line

  const auto handle = [&](std::vector<SimEvent> events) {
    for (auto& event : events) {
      if (auto* obs = std::get_if<Observation>(&event)) {
        if (auto record = switch_->complete(*obs)) learner_->observe(*record);
        if (obs->act) to_act = *obs;
      } else {
        const auto& episode = std::get<EpisodeSummary>(event);
        result.episodes.push_back(episode);
        if (run_dir_) run_dir_->append_episode(episode);
        if (evaluations.add(episode)) {
          const EvaluationResult& eval = evaluations.result();
          if (run_dir_) run_dir_->append_progress(eval, seconds_since(started));
          char line[256];
          std::snprintf(line, sizeof(line), "evaluation at %llu steps: return %.2f (std %.2f), decisions %.1f, fast steps %.1f",
                        static_cast<unsigned long long>(eval.total_steps), eval.return_mean, eval.return_std,
                        eval.decisions, eval.fast_steps);
          log(line);
        }
      }
    }
  };

  handle(sim_->start());
  while (!sim_->finished()) {
    handle(sim_->on_action(act(to_act)));
    const double since_report = seconds_since(last_report);
    if (since_report >= 10.0) {
      last_report = Clock::now();
      const double elapsed = seconds_since(started);
      const double rate = static_cast<double>(sim_->total_steps()) / elapsed;
      const double eta = rate > 0 ? static_cast<double>(config_.steps - sim_->total_steps()) / rate : 0.0;
      const LearnerStats& stats = learner_->stats();
      const std::string recent = format_step_time(stats, since_report, reported);
      reported = stats;
      char line[384];
      std::snprintf(line, sizeof(line), "step %llu/%llu  %.1f steps/s  last eval %.2f  ETA %.0f s  (%s)",
                    static_cast<unsigned long long>(sim_->total_steps()), static_cast<unsigned long long>(config_.steps),
                    rate, evaluations.history().empty() ? 0.0 : evaluations.result().return_mean, eta, recent.c_str());
      log(line);
    }
  }
  result.evaluations = evaluations.history();
  result.learner = learner_->stats();
  result.wall_seconds = seconds_since(started);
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
