// The learner node's side of a checkpoint. In the node graph the parts of one arrive on separate
// topics, in no fixed order: the transitions from the switch, the episodes and the sim's part
// from the sim. The checkpoint at step N is due once the learner has learned the transition that
// ends an episode at N training steps (the rule of run/checkpoint_schedule.h, seen from the
// transitions), and is complete once the sim's part for N and every episode the sim published
// before it are in. Transitions of step N on wait meanwhile, so that what is written is the
// learner at N.
#pragma once

#include <cstdint>
#include <iterator>
#include <map>
#include <optional>
#include <string>

#include "tla_core/common/observation.h"
#include "tla_core/run/checkpoint_schedule.h"

namespace tla {

class CheckpointAssembly {
 public:
  // every: training steps between checkpoints (0: none); run_steps: the run's length (no
  // checkpoint at its end, where the sim publishes no next episode).
  CheckpointAssembly(std::uint64_t every, std::uint64_t run_steps) : schedule_(every), run_steps_(run_steps) {}

  // The run went on from the checkpoint at `step`.
  void resumed_at(std::uint64_t step);
  // Whether the transition of total_step waits for the pending checkpoint.
  bool holds(std::uint64_t total_step) const { return pending_ && total_step >= *pending_; }
  // After the learner learned a record.
  void learned(const StepRecord& record);
  // The sim's part of the checkpoint at `step`: its state and the episodes it had published.
  void add_sim_part(std::uint64_t step, std::uint64_t episodes, std::string state);

  struct Complete {
    std::uint64_t step;
    const std::string& sim_state;
  };
  // The pending checkpoint once every part is in, given the episodes recorded so far.
  std::optional<Complete> complete(std::uint64_t episodes_recorded) const;
  // The pending checkpoint was written.
  void written();
  std::optional<std::uint64_t> pending() const { return pending_; }
  // What the pending checkpoint still waits for, for a warning ("" if nothing).
  std::string missing(std::uint64_t episodes_recorded) const;

 private:
  struct SimPart {
    std::uint64_t episodes;
    std::string state;
  };
  CheckpointSchedule schedule_;
  std::uint64_t run_steps_;
  std::optional<std::uint64_t> pending_;
  std::map<std::uint64_t, SimPart> sim_parts_;  // by step; a few at most
};

}  // namespace tla
