// What a training run's parts share: what the run tells the node that holds it (RunEvents), what
// became of an input (Input), and the parts of the run both training modes work on
// (TrainingContext: run/sync_training.h, run/async_training.h), owned by the LearnerRun
// (run/learner_run.h) that holds the mode and outlives it.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "tla_core/run/crash_point.h"
#include "tla_core/sync/handshake.h"

namespace tla {

class Learner;
class RunJournal;
struct TrainConfig;

// What became of an input.
// kDropped: the asynchronous mode's, a transition that does not follow its group's last one.
enum class Input { kUsed, kDuplicate, kRejected, kDropped };

struct RunEvents {
  std::function<void(const std::string&)> info, warn, error;
  // Networks an update made current for observations that waited for it.
  std::function<void(const NetworkUse&)> send_weights;
  // What the pending checkpoint waits for from the sim ("": nothing any more).
  std::function<void(const std::string&)> checkpoint_waits;
  // The run is complete: the final evaluation (or the weights' evaluation) is recorded.
  std::function<void()> completed;
};

struct TrainingContext {
  const TrainConfig& config;
  Learner& learner;
  RunJournal& journal;
  const RunEvents& events;
  std::function<double()> run_seconds;  // the run's wall time, what a checkpoint records
  CheckpointStageHook crash_hook;       // fault injection for the tests (run/crash_point.h)
};

}  // namespace tla
