// A training run as the graph's learner node holds it, with nothing of ROS: the learner, the
// run's files (run/run_journal.h), the checkpoint whose parts arrive on separate topics
// (run/checkpoint_assembly.h) and the transitions that wait for it, the episodes recorded once
// each, and which networks each observation wants (sync/handshake.h). The node converts
// messages, calls in, and publishes what it is told to. With a weights directory it evaluates
// saved weights instead of learning, and writes nothing of the training run's files.
//
// In the asynchronous mode (config sync=false) the learner runs on its own thread
// (run/async_learner.h): transitions of any number of actor groups are pushed to it in each
// group's order (one that does not follow its group's last is dropped, and the group's records
// with it until its next episode starts), and the node sends the newest weights whenever
// weights_to_send() has them. Every checkpoint period of transitions pushed, the thread parks
// while the learner and the run's files are written, with no sim part: the sims never go back.
// A learner started again goes on from there with the sims that kept running: the transitions
// and episodes since that checkpoint are lost, and each group is taken up at its next episode's
// start; its weights go out as the versions after those the policies hold. Once every training
// step is in (or the final evaluation is), the thread stops and its last weights are sent: the
// ones the final evaluation acts with and the run saves.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "tla_core/common/observation.h"
#include "tla_core/run/checkpoint_assembly.h"
#include "tla_core/run/crash_point.h"
#include "tla_core/run/async_learner.h"
#include "tla_core/run/progress_line.h"
#include "tla_core/run/run_journal.h"
#include "tla_core/run/train_config.h"
#include "tla_core/sync/handshake.h"
#include "tla_core/tla/record_sequence.h"
#include "tla_core/tla/learner.h"

namespace tla {

// What became of an input.
// kDropped: the asynchronous mode's, a transition that does not follow its group's last one.
enum class Input { kUsed, kDuplicate, kRejected, kDropped };

class LearnerRun {
 public:
  struct Options {
    std::string run_dir;
    std::string weights_dir;  // evaluate the weights here instead of learning ("": learn)
    std::uint32_t generation = 0;  // of the run: it grows each time the run goes back to a checkpoint
    bool complete = false;         // the run was found complete: record nothing more
    CheckpointStageHook crash_hook;  // fault injection for the tests (run/crash_point.h)
  };
  struct Events {
    std::function<void(const std::string&)> info, warn, error;
    // Networks an update made current for observations that waited for it.
    std::function<void(const NetworkUse&)> send_weights;
    // What the pending checkpoint waits for from the sim ("": nothing any more).
    std::function<void(const std::string&)> checkpoint_waits;
    // The run is complete: the final evaluation (or the weights' evaluation) is recorded.
    std::function<void()> completed;
  };
  // seconds: a steady clock; the run's wall time counts from the clock's value now. Throws
  // InvalidInput for an empty run_dir, or weights that do not fit the config.
  LearnerRun(const TrainConfig& config, Options options, Events events, std::function<double()> seconds);

  // Where the sim goes on from: the newest whole checkpoint, with the learner and the run's files
  // as they were there, or the start of the run if there is none. The asynchronous mode's has no
  // sim state (the sims go on where they are); it is called before the first transition.
  struct SimResume {
    std::uint64_t step = 0;
    std::uint64_t episodes = 0;
    std::string state;  // empty: from the start
  };
  SimResume resume();

  // A training step's transition (of actor group record.actor); gate_version: the version its
  // gate acted with.
  Input add_transition(const StepRecord& record, std::uint64_t gate_version);
  // The sim's part of the checkpoint at `step`: its state and the episodes it had published.
  void add_sim_part(std::uint64_t step, std::uint64_t episodes, std::string state);
  Input add_episode(const EpisodeSummary& episode);

  // The networks to send for an observation now (none: it uses none, or they go after the
  // update that makes its version). repeat: the sim sent it again after a stall, so a message
  // may have been lost; send again even what was sent.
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
  bool training_ended() const { return asynchronous() && !async_; }
  std::uint64_t version() const;
  LearnerStats stats() const;
  StoredTransitions stored() const;
  // The asynchronous mode: weights newer than the last returned, once each (null: none).
  std::shared_ptr<const LearnerSnapshot> weights_to_send();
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
  std::uint64_t checkpoint_step() const { return checkpoint_step_; }
  std::uint64_t last_gate_version() const { return last_gate_version_; }
  // The progress line, every few seconds of a run still learning.
  std::optional<std::string> progress();

 private:
  void learn(const StepRecord& record, std::uint64_t gate_version);
  Input push(const StepRecord& record, std::uint64_t behaviour_version);
  void end_training();
  void write_async_checkpoint();
  std::shared_ptr<const LearnerSnapshot> acting_weights() const;
  void try_checkpoint();
  void end_evaluation();
  double run_seconds() const { return wall_before_ + seconds_() - started_; }

  TrainConfig config_;
  Options options_;
  Events events_;
  std::function<double()> seconds_;
  double started_;
  double wall_before_ = 0.0;  // the run's wall seconds at the checkpoint it went on from
  std::unique_ptr<Learner> learner_;
  RunJournal journal_;
  CheckpointAssembly assembly_;
  WeightsDemand demand_;
  std::optional<ProgressLine> progress_;  // of this process: a resumed run's starts at its checkpoint
  struct Held {
    StepRecord record;
    std::uint64_t gate_version;
  };
  std::deque<Held> held_;                      // waiting for the pending checkpoint
  std::set<std::uint64_t> recorded_episodes_;  // ids, so a repeat is recorded once
  using ObservationKey = std::tuple<std::uint64_t, int, bool>;  // episode, step, act
  std::optional<ObservationKey> last_observation_;
  std::uint64_t checkpoint_step_ = 0;
  std::uint64_t last_gate_version_ = 0;
  bool complete_ = false;
  // The asynchronous mode's.
  std::unique_ptr<AsyncLearner> async_;  // until the training has ended
  std::optional<AsyncStats> async_final_;
  std::vector<RecordSequence> sequences_;  // by actor group
  std::uint64_t pushed_ = 0;
  bool resumed_ = false;  // went on from a checkpoint of the run's earlier learner
  std::uint64_t dropped_ = 0;
  std::shared_ptr<const LearnerSnapshot> sent_;  // the newest weights handed to the node
  std::shared_ptr<const LearnerSnapshot> final_weights_;  // once the training has ended
  std::uint64_t deadline_misses_ = 0;
};

}  // namespace tla
