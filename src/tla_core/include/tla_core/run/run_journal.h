// Everything a training run writes, for tla_train's trainer and the graph's learner node alike:
// the config, the run recorder's files (episodes, progress, timing), the weights at each
// evaluation and at the end, final_evaluation.txt, the checkpoints the run resumes from, and
// the log line of each. Without a run directory it keeps the episodes and evaluations in memory
// and writes nothing.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "tla_core/run/checkpoint_store.h"
#include "tla_core/run/crash_point.h"
#include "tla_core/run/run_directory.h"
#include "tla_core/run/run_recorder.h"
#include "tla_core/run/run_state.h"
#include "tla_core/run/train_config.h"
#include "tla_core/tla/learner.h"

namespace tla {

class RunJournal {
 public:
  using Log = std::function<void(const std::string&)>;
  // run_dir empty: nothing is written. Writes config.yaml.
  RunJournal(const TrainConfig& config, const std::string& run_dir);

  bool writes() const { return static_cast<bool>(dir_); }
  const RunRecorder& recorder() const { return recorder_; }
  RunRecorder& recorder() { return recorder_; }

  // Records an episode. When it completes an evaluation: saves the learner's networks under
  // checkpoints/step_<N> and returns the evaluation's log line.
  std::optional<std::string> add_episode(const EpisodeSummary& episode, double wall_seconds, const Learner& learner);
  // The same, saving the networks the policies acted with (the asynchronous mode's copies).
  std::optional<std::string> add_episode(const EpisodeSummary& episode, double wall_seconds, const Mlp& slow,
                                         const Mlp& fast, const Mlp& gate);
  // Whether the last evaluation recorded is the run's final one (metrics/evaluation.h ends_run).
  bool ended() const;
  // At the end of the run: the final weights, and final_evaluation.txt of the last evaluation.
  // Returns its table ("" without an evaluation).
  std::string finish(const Learner& learner);
  std::string finish(const Mlp& slow, const Mlp& fast, const Mlp& gate);

  // Writes the checkpoint at `step` (the sim's part: SimDriver::save's bytes; open: Learner::save's)
  // and returns its log line. Throws what the store throws; the previous checkpoint stays the one
  // to resume from.
  std::string write_checkpoint(std::uint64_t step, double wall_seconds, const std::string& sim_state,
                               Learner& learner, OpenEpisodes open, const CheckpointStageHook& hook = {});
  // The run as it was at the newest whole checkpoint: the learner and the recorder restored, the
  // header (step, wall time, the sim's part) returned; none if there is no checkpoint (logs the
  // ones skipped). Throws InvalidInput if the checkpoint is of another configuration.
  std::optional<RunStateHeader> resume(Learner& learner, const Log& log);
  // "<run dir>/resume": where the checkpoints are.
  std::string checkpoint_directory() const;
  // "<run dir>/resume/step_<step>/state.bin": a checkpoint's state, as the logs name it.
  std::string checkpoint_state_path(std::uint64_t step) const;

 private:
  std::string config_yaml_;
  std::string label_;  // "<env> seed <seed>", the final table's row
  std::uint64_t steps_;
  std::unique_ptr<RunDirectory> dir_;
  RunRecorder recorder_;
  std::unique_ptr<CheckpointStore> checkpoints_;
};

// Saved weights (<dir>/{slow,fast,gate}.bin) for the policies to act with. Throws InvalidInput
// naming a file that cannot be read or a shape that does not fit the learner.
void load_weights(Learner& learner, const std::string& dir);
// The evaluation of a run's saved weights, written as a table with the training curve's AUC (the
// run's progress.csv) to `path` (default <run_dir>/evaluation.txt); returns the table.
std::string write_weights_evaluation(const std::string& run_dir, EvaluationResult eval, const std::string& label,
                                     const std::string& path = "");
// The file name an evaluation of saved weights is written under: evaluation.txt with the learned
// gate, evaluation_gate_open.txt or evaluation_gate_closed.txt with one held by eval_gate, so that
// reading a layer alone never replaces the controller's own table.
std::string weights_evaluation_file(const TrainConfig& config);
// What an evaluation table's label adds for a gate held by eval_gate (", gate open" or
// ", gate closed"); nothing with the learned gate.
std::string held_gate_label(const TrainConfig& config);

// "evaluation at N steps: return R (std S), decisions D, fast steps F"
std::string evaluation_line(const EvaluationResult& eval);

}  // namespace tla
