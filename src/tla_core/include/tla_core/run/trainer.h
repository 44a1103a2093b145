// The in-process trainer: the sim driver, the slow, fast and gate policies, the switch and the
// learner of the node graph, called in the graph's sync-mode order inside one process. In the
// asynchronous mode (the config's sync=false) the learner runs on a thread of its own (run/async_learner.h)
// and the training steps keep a fixed rate (run/control_clock.h): not deterministic. Its
// checkpoints are sync mode's, the learner's thread parked while they are written, and a run
// resumed from one goes on from there, but not as the run would have.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tla_core/agents/actor_policy.h"
#include "tla_core/agents/gate_policy.h"
#include "tla_core/metrics/evaluation.h"
#include "tla_core/run/async_learner.h"
#include "tla_core/run/checkpoint_schedule.h"
#include "tla_core/run/checkpoint_store.h"
#include "tla_core/run/components.h"
#include "tla_core/run/crash_point.h"
#include "tla_core/run/run_directory.h"
#include "tla_core/run/run_journal.h"
#include "tla_core/run/sim_driver.h"
#include "tla_core/run/train_config.h"
#include "tla_core/tla/learner.h"
#include "tla_core/tla/switch.h"
#include "tla_core/tla/window_rule.h"

namespace tla {

struct TrainResult {
  std::vector<EvaluationResult> evaluations;
  std::vector<EpisodeSummary> episodes;  // training and evaluation, in order (a resumed run's too)
  LearnerStats learner;
  double wall_seconds = 0.0;  // a resumed run's includes the time before its checkpoint
  // The asynchronous mode's: the learner's counts, ratio and lag, and the training steps whose
  // action was ready only after their tick.
  std::optional<AsyncStats> async;
  std::uint64_t deadline_misses = 0;
};


class Trainer {
 public:
  using Log = std::function<void(const std::string&)>;
  // Called between the stages of each checkpoint write (run/crash_point.h).
  using CheckpointHook = CheckpointStageHook;
  // run_dir empty: write nothing (and take no checkpoints).
  Trainer(const TrainConfig& config, const std::string& run_dir);
  // Before run(): goes on from the run directory's newest whole checkpoint. Returns false, and
  // the run starts from the beginning, if there is none. Logs the checkpoint it resumes from and
  // each one it skipped. Throws InvalidInput if the checkpoint is of another configuration.
  bool resume(const Log& log);
  void set_checkpoint_hook(CheckpointHook hook) { checkpoint_hook_ = std::move(hook); }
  // Called at every step, with the observation acted on, the action chosen for it and the env
  // it comes from, before the env steps (render_episode draws its frames here).
  using StepHook = std::function<void(const Observation&, const ExecutedAction&, const Env&)>;
  void set_step_hook(StepHook hook) { step_hook_ = std::move(hook); }
  TrainResult run(const Log& log);
  // Acts with the weights saved in dir (slow.bin, fast.bin, gate.bin), e.g. for a run of 0 steps
  // that only evaluates. Throws InvalidInput for a missing file or a shape that does not match.
  void load_weights(const std::string& dir);
  void load_weights(const Mlp& slow, const Mlp& fast, const Mlp& gate) { learner_->load(slow, fast, gate); }
  const Learner& learner() const { return *learner_; }

 private:
  ExecutedAction act(const Observation& obs);
  // The networks the policies act with: the learner's, or in the asynchronous mode its copies.
  const Mlp& slow_actor() const { return async_ ? networks_->slow : learner_->slow_actor(); }
  const Mlp& fast_actor() const { return async_ ? networks_->fast : learner_->fast_actor(); }
  const Mlp& gate_network() const { return async_ ? networks_->gate : learner_->gate_network(); }
  // At a checkpoint's observation (CheckpointSchedule): everything the run needs to go on.
  void write_checkpoint(std::uint64_t step, double wall_seconds, const Log& log);

  TrainConfig config_;
  WindowRule window_rule_;
  int action_dim_ = 0;
  std::unique_ptr<SimDriver> sim_;
  std::unique_ptr<Learner> learner_;
  std::unique_ptr<TlaSwitch> switch_;
  std::unique_ptr<Policy> slow_policy_;
  std::unique_ptr<Policy> fast_policy_;
  std::unique_ptr<GateChooser> gate_policy_;
  RunJournal journal_;
  CheckpointSchedule schedule_;
  CheckpointHook checkpoint_hook_;
  StepHook step_hook_;
  std::vector<SimEvent> resumed_events_;  // what resume() left to act on
  bool resumed_ = false;
  double wall_before_ = 0.0;  // wall seconds the run had taken at the checkpoint it resumed from
  std::unique_ptr<AsyncLearner> async_;                // during an asynchronous run
  std::shared_ptr<const LearnerSnapshot> networks_;     // the copies the current step acts with
};

// One evaluation of a run directory's saved weights (weights_dir, default run_dir/weights; or a
// checkpoint's, run_dir/checkpoints/step_<N>) with its config (run_dir/config.yaml and
// `overrides`), in this process: `tla_train --eval-only`. An override of a key the evaluation sets
// itself (steps, replay_capacity, sync, actor_groups, actor_group, parallel_updates) throws
// InvalidInput.
TrainResult evaluate_saved_weights(const std::string& run_dir, const std::vector<std::string>& overrides,
                                   const std::string& weights_dir = "");

// One evaluation of these networks on the config's evaluation env, in this process, as
// `tla_train --eval-only` runs it (no training steps, no clock): its episodes, numbered as that
// run numbers them, at total_steps 0.
std::vector<EpisodeSummary> evaluate_networks(const TrainConfig& config, const Mlp& slow, const Mlp& fast,
                                              const Mlp& gate);

}  // namespace tla
