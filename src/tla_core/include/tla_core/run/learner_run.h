// A training run as the graph's learner node holds it, with nothing of ROS: the learner, the
// run's files (run/run_journal.h), the episodes recorded once each, the progress line, and the
// training in its mode: run/sync_training.h (config sync=true: the learner on the caller's
// thread, checkpoints with the sim's part, weights sent for the observations that want them) or
// run/async_training.h (sync=false: the learner on a thread of its own, actor groups pushing to
// it). The node converts messages, calls in, and publishes what it is told to. With a weights
// directory it evaluates saved weights instead of learning, with neither mode, and writes nothing
// of the training run's files; a run found complete has neither either.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <tuple>

#include "tla_core/common/observation.h"
#include "tla_core/run/async_training.h"
#include "tla_core/run/crash_point.h"
#include "tla_core/run/progress_line.h"
#include "tla_core/run/run_journal.h"
#include "tla_core/run/sync_training.h"
#include "tla_core/run/train_config.h"
#include "tla_core/run/training_context.h"
#include "tla_core/sync/handshake.h"
#include "tla_core/tla/learner.h"

namespace tla {

class LearnerRun {
 public:
  struct Options {
    std::string run_dir;
    std::string weights_dir;  // evaluate the weights here instead of learning ("": learn)
    std::uint32_t generation = 0;  // of the run: it grows each time the run goes back to a checkpoint
    bool complete = false;         // the run was found complete: record nothing more
    CheckpointStageHook crash_hook;  // fault injection for the tests (run/crash_point.h)
  };
  using Events = RunEvents;
  // seconds: a steady clock; the run's wall time counts from the clock's value now. Throws
  // InvalidInput for an empty run_dir, or weights that do not fit the config.
  LearnerRun(const TrainConfig& config, Options options, Events events, std::function<double()> seconds);
  // The training modes hold references to its parts.
  LearnerRun(const LearnerRun&) = delete;
  LearnerRun& operator=(const LearnerRun&) = delete;

  // Where the sim goes on from: the newest whole checkpoint, with the learner and the run's files
  // as they were there, or the start of the run if there is none. The asynchronous mode's has no
  // sim state (the sims go on where they are); it is called before the first transition. From
  // the checkpoint at the training's end it also runs the final evaluation, in process
  // (async_training.h), and completes the run. Throws InvalidInput for a run evaluating saved
  // weights or found complete.
  struct SimResume {
    std::uint64_t step = 0;
    std::uint64_t episodes = 0;
    std::string state;  // empty: from the start
  };
  SimResume resume();

  // A training step's transition (of actor group record.actor); gate_version: the version its
  // gate acted with. kDuplicate for a run evaluating saved weights or found complete.
  Input add_transition(const StepRecord& record, std::uint64_t gate_version);
  // The sim's part of the checkpoint at `step`: its state and the episodes it had published.
  void add_sim_part(std::uint64_t step, std::uint64_t episodes, std::string state);
  Input add_episode(const EpisodeSummary& episode);

  // The networks to send for an observation now (none: it uses none, or they go after the
  // update that makes its version). repeat: the sim sent it again after a stall, so a message
  // may have been lost; send again even what was sent. Networks only in the synchronous mode's
  // training: the asynchronous mode sends the newest as they come (weights_to_send), and saved
  // weights or a complete run's go out once, current for every version.
  struct Wanted {
    NetworkUse networks;
    bool repeat = false;
  };
  Wanted at_observation(const Observation& obs);

  // The learner. In the asynchronous mode it is its thread's until the training has ended:
  // read stats(), stored() and version() instead.
  const Learner& learner() const { return *learner_; }
  bool asynchronous() const { return !config_.sync && learning(); }
  // The asynchronous mode: every training step is in, or the final evaluation has begun.
  bool training_ended() const { return asynchronous() && (!async_ || async_->ended()); }
  std::uint64_t version() const;
  LearnerStats stats() const;
  StoredTransitions stored() const;
  // The asynchronous mode: weights newer than the last returned, once each (null: none).
  std::shared_ptr<const LearnerSnapshot> weights_to_send();
  // The node has sent them: what waited for the training's last weights to go out (the end's
  // checkpoint) is done now.
  void weights_sent();
  // The asynchronous mode's counts, ratio and lag (the final ones once the training ended);
  // dropped: the transitions lost on the way (gaps in a group's steps) and those the sequence
  // check dropped.
  std::optional<AsyncStats> async_stats() const;
  // Steps whose action missed its deadline, summed over the episodes recorded.
  std::uint64_t deadline_misses() const { return deadline_misses_; }
  // Through which version each network stays current; saved weights, through every version.
  ValidThrough valid_through() const;
  bool learning() const { return options_.weights_dir.empty(); }
  bool complete() const { return complete_; }
  std::uint64_t checkpoint_step() const;
  std::uint64_t last_gate_version() const { return sync_ ? sync_->last_gate_version() : 0; }
  // The progress line, every few seconds of a run still learning.
  std::optional<std::string> progress();

 private:
  double run_seconds() const { return wall_before_ + seconds_() - started_; }
  void end_run();
  void evaluate_final_weights();

  TrainConfig config_;
  Options options_;
  Events events_;
  std::function<double()> seconds_;
  double started_;
  double wall_before_ = 0.0;  // the run's wall seconds at the checkpoint it went on from
  std::unique_ptr<Learner> learner_;
  RunJournal journal_;
  std::optional<ProgressLine> progress_;  // of this process: a resumed run's starts at its checkpoint
  std::set<std::uint64_t> recorded_episodes_;  // ids, so a repeat is recorded once
  using ObservationKey = std::tuple<std::uint64_t, int, bool>;  // episode, step, act
  std::optional<ObservationKey> last_observation_;
  bool complete_ = false;
  std::uint64_t deadline_misses_ = 0;
  // The training, by mode; after the parts above, which they hold references to.
  std::optional<SyncTraining> sync_;
  std::optional<AsyncTraining> async_;
};

}  // namespace tla
