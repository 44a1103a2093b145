// The asynchronous mode's training (config sync=false), for run/learner_run.h: the learner runs
// on its own thread (run/async_learner.h). Transitions of any number of actor groups are pushed
// to it in each group's order: one that does not follow its group's last is dropped, and the
// group's records with it until its next episode starts. The node sends the newest weights
// whenever weights_to_send() has them.
//
// Every checkpoint period of transitions pushed, the thread parks while the learner and the run's
// files are written, with no sim part: the sims never go back. A learner started again goes on
// from there with the sims that kept running: the transitions and episodes since that checkpoint
// are lost, and each group is taken up at its next episode's start; its weights go out as the
// versions after those the policies hold. Once every training step is in (or the final
// evaluation is), the thread stops and its last weights are sent: the ones the final evaluation
// acts with and the run saves. That end is a checkpoint too, at the run's step count, written once
// those weights are out: a learner that goes on from it starts with the training ended
// (LearnerRun evaluates its weights).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "tla_core/run/async_learner.h"
#include "tla_core/run/run_state.h"
#include "tla_core/run/training_context.h"
#include "tla_core/tla/record_sequence.h"

namespace tla {

class AsyncTraining {
 public:
  // Starts the learner's thread: the learner is the thread's until the training has ended.
  explicit AsyncTraining(TrainingContext context);

  // Restores the learner from the newest checkpoint, if any (its header returned), before the
  // first transition; from the end's, the training has ended. Throws InvalidInput after it.
  std::optional<RunStateHeader> resume();
  // A training step's transition of actor group record.actor, acted with behaviour_version.
  Input push(const StepRecord& record, std::uint64_t behaviour_version);
  // Stops the learner's thread; its last weights go out next and are the ones the run saves.
  void end();
  // After end(), once: the end's checkpoint. Called once its weights are out (the sims' final
  // evaluation does not wait for them), and before the final evaluation's first episode is
  // recorded (the checkpoint holds none of it).
  void write_end_checkpoint();
  // Every training step is in, or the final evaluation has begun.
  bool ended() const { return !thread_; }

  // Weights newer than the last returned, once each (null: none).
  std::shared_ptr<const LearnerSnapshot> weights_to_send();
  // The weights the policies act with: after the training, its last; before, the newest sent.
  // Shared: the thread may publish newer ones while they are in use.
  std::shared_ptr<const LearnerSnapshot> acting_weights() const;
  // The counts, ratio and lag (the final ones once the training ended); dropped: the
  // transitions lost on the way (gaps in a group's steps) and those the sequence check dropped.
  AsyncStats stats() const;
  // The version of the newest weights, as the policies number them.
  std::uint64_t version() const;
  LearnerStats learner_stats() const;
  StoredTransitions stored() const;
  std::uint64_t checkpoint_step() const { return checkpoint_step_; }

 private:
  void start_thread();
  // The learner (on its parked thread, or here once it has stopped) and the run's files.
  void write_checkpoint(std::uint64_t step);
  // The learner's networks as the training's last, numbered version_offset past its own.
  void keep_final_weights(std::uint64_t version_offset);

  TrainingContext context_;
  UpdateBudget budget_;
  std::unique_ptr<AsyncLearner> thread_;  // until the training has ended
  std::optional<AsyncStats> final_stats_;
  std::shared_ptr<const LearnerSnapshot> final_weights_;  // once the training has ended
  std::vector<RecordSequence> sequences_;                 // by actor group
  std::uint64_t pushed_ = 0;
  bool resumed_ = false;  // went on from a checkpoint of the run's earlier learner
  std::uint64_t dropped_ = 0;
  std::shared_ptr<const LearnerSnapshot> sent_;  // the newest weights handed to the node
  std::uint64_t checkpoint_step_ = 0;
  bool end_checkpoint_due_ = false;
};

}  // namespace tla
