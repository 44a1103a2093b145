#include "tla_core/run/run_journal.h"

#include <chrono>
#include <cstdio>

#include "tla_core/common/durable_file.h"
#include "tla_core/common/error.h"
#include "tla_core/nn/network_file.h"

namespace tla {

std::string evaluation_line(const EvaluationResult& eval) {
  char line[256];
  std::snprintf(line, sizeof(line), "evaluation at %llu steps: return %.2f (std %.2f), decisions %.1f, fast steps %.1f",
                static_cast<unsigned long long>(eval.total_steps), eval.return_mean, eval.return_std, eval.decisions,
                eval.fast_steps);
  return line;
}

void load_weights(Learner& learner, const std::string& dir) {
  learner.load(load_network(dir + "/slow.bin"), load_network(dir + "/fast.bin"), load_network(dir + "/gate.bin"));
}

std::string write_weights_evaluation(const std::string& run_dir, EvaluationResult eval, const std::string& label,
                                     const std::string& path) {
  eval.auc = run_auc(run_dir);
  const std::string table = format_table({label}, {eval});
  write_file_durably(path.empty() ? run_dir + "/evaluation.txt" : path, table);
  return table;
}

std::string weights_evaluation_file(const TrainConfig& config) {
  return config.eval_gate == "learned" ? "evaluation.txt" : "evaluation_gate_" + config.eval_gate + ".txt";
}

std::string held_gate_label(const TrainConfig& config) {
  return config.eval_gate == "learned" ? "" : ", gate " + config.eval_gate;
}

RunJournal::RunJournal(const TrainConfig& config, const std::string& run_dir)
    : config_yaml_(config.to_yaml()),
      label_(config.env + " seed " + std::to_string(config.seed)),
      steps_(config.steps),
      recorder_(config.eval_episodes, config.return_range(), run_dir) {
  if (run_dir.empty()) return;
  dir_ = std::make_unique<RunDirectory>(run_dir);
  dir_->write_config(config_yaml_);
  checkpoints_ = std::make_unique<CheckpointStore>(run_dir);
}

std::optional<std::string> RunJournal::add_episode(const EpisodeSummary& episode, double wall_seconds,
                                                   const Learner& learner) {
  return add_episode(episode, wall_seconds, learner.slow_actor(), learner.fast_actor(), learner.gate_network());
}

std::optional<std::string> RunJournal::add_episode(const EpisodeSummary& episode, double wall_seconds,
                                                   const Mlp& slow, const Mlp& fast, const Mlp& gate) {
  if (!recorder_.add(episode, wall_seconds)) return std::nullopt;
  const EvaluationResult& eval = recorder_.last_evaluation();
  if (dir_) dir_->save_weights(slow, fast, gate, "checkpoints/step_" + std::to_string(eval.total_steps));
  return evaluation_line(eval);
}

bool RunJournal::ended() const {
  return !recorder_.evaluations().empty() && ends_run(recorder_.last_evaluation().total_steps, steps_);
}

std::string RunJournal::finish(const Learner& learner) {
  return finish(learner.slow_actor(), learner.fast_actor(), learner.gate_network());
}

std::string RunJournal::finish(const Mlp& slow, const Mlp& fast, const Mlp& gate) {
  if (dir_) dir_->save_weights(slow, fast, gate, "weights");
  if (recorder_.evaluations().empty()) return "";
  const std::string table = format_table({label_}, {recorder_.evaluations().back()});
  if (dir_) dir_->write_text("final_evaluation.txt", table);
  return table;
}

std::string RunJournal::write_checkpoint(std::uint64_t step, double wall_seconds, const std::string& sim_state,
                                         Learner& learner, OpenEpisodes open, const CheckpointStageHook& hook) {
  if (!checkpoints_) throw InvalidInput("checkpoint: the run has no run directory");
  const auto started = std::chrono::steady_clock::now();
  const std::string state = save_run_state(RunStateHeader{config_yaml_, step, wall_seconds, sim_state}, learner, open, recorder_);
  recorder_.sync();
  CheckpointStore::StageHook stage_hook;
  if (hook) stage_hook = [&hook, step](const char* stage) { hook(step, stage); };
  checkpoints_->write(step, state, learner.replay(), stage_hook);
  char line[192];
  std::snprintf(line, sizeof(line), "checkpoint at %llu steps: %s/step_%llu (state %.1f MB) in %.2f s",
                static_cast<unsigned long long>(step), checkpoints_->directory().c_str(),
                static_cast<unsigned long long>(step), static_cast<double>(state.size()) / 1e6,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  return line;
}

std::optional<RunStateHeader> RunJournal::resume(Learner& learner, const Log& log) {
  if (!checkpoints_) throw InvalidInput("resume: the run has no run directory");
  const std::optional<Checkpoint> checkpoint = checkpoints_->load_latest(log);
  if (!checkpoint) return std::nullopt;
  const std::string source = checkpoint_state_path(checkpoint->step);
  RunStateHeader header = restore_run_state(checkpoint->state, source, config_yaml_, learner, recorder_);
  if (header.step != checkpoint->step) throw InvalidInput(source + ": holds step " + std::to_string(header.step));
  checkpoints_->restore_replay(*checkpoint, learner.replay());
  return header;
}

std::string RunJournal::checkpoint_directory() const { return checkpoints_ ? checkpoints_->directory() : ""; }

std::string RunJournal::checkpoint_state_path(std::uint64_t step) const {
  return checkpoint_directory() + "/step_" + std::to_string(step) + "/state.bin";
}

}  // namespace tla
