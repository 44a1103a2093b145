// The synchronous mode's training, for run/learner_run.h: the learner learns each training step's
// transition in the sim's order, on the caller's thread. Observations say which networks they
// want (sync/handshake.h), and an update sends those that waited for it. A checkpoint's parts
// arrive on separate topics (run/checkpoint_assembly.h): the learner's at its step, the sim's and
// the episodes before it later, so the transitions after the step wait until it is written.
#pragma once

#include <cstdint>
#include <deque>
#include <string>

#include "tla_core/common/observation.h"
#include "tla_core/run/checkpoint_assembly.h"
#include "tla_core/run/training_context.h"
#include "tla_core/sync/handshake.h"

namespace tla {

class SyncTraining {
 public:
  explicit SyncTraining(TrainingContext context);

  // The run went on from the checkpoint at `step`.
  void resumed_at(std::uint64_t step);
  // Training step t's transition; gate_version: the version its gate acted with.
  Input add_transition(const StepRecord& record, std::uint64_t gate_version);
  // The sim's part of the checkpoint at `step`: its state and the episodes it had published.
  void add_sim_part(std::uint64_t step, std::uint64_t episodes, std::string state);
  // An episode was recorded: the pending checkpoint may have all its parts.
  void episode_recorded() { try_checkpoint(); }
  // The networks to send for an observation now (none: it uses none, or they go after the
  // update that makes its version).
  NetworkUse wanted(const Observation& obs);

  std::uint64_t checkpoint_step() const { return checkpoint_step_; }
  std::uint64_t last_gate_version() const { return last_gate_version_; }

 private:
  void learn(const StepRecord& record, std::uint64_t gate_version);
  void try_checkpoint();

  TrainingContext context_;
  CheckpointAssembly assembly_;
  WeightsDemand demand_;
  struct Held {
    StepRecord record;
    std::uint64_t gate_version;
  };
  std::deque<Held> held_;  // waiting for the pending checkpoint
  std::uint64_t checkpoint_step_ = 0;
  std::uint64_t last_gate_version_ = 0;
};

}  // namespace tla
