// What the trainer and the learner node need of any algorithm's learner (the network
// algorithms' TlaLearner, tla/tla_learner.h; the gridworlds' TabularLearner,
// tla/tabular_learner.h).
#pragma once

#include <cstdint>
#include <vector>

#include "tla_core/common/observation.h"
#include "tla_core/nn/mlp.h"
#include "tla_core/replay/replay_buffer.h"
#include "tla_core/sync/handshake.h"
#include "tla_core/tla/learner_config.h"
#include "tla_core/tla/learner_stats.h"

namespace tla {

class ArchiveReader;
class ArchiveWriter;

// Transitions held for each agent (replay buffer sizes, or transitions seen by a tabular agent).
struct StoredTransitions {
  std::size_t slow = 0;
  std::size_t fast = 0;
  std::size_t gate = 0;
};


// Why a learner has no asynchronous mode (the tabular agents); the message store throws.
extern const char* const kNoAsyncMode;

// What the trainer and the learner node need of any algorithm's learner.
// What a checkpoint does with the episodes a learner is inside (Learner::save).
enum class OpenEpisodes { kRefused, kDropped };

class Learner {
 public:
  virtual ~Learner() = default;
  // Stores the step and runs this step's updates. Throws InvalidInput (and changes nothing)
  // for a record with wrong dimensions, non-finite values or out of sequence.
  virtual void observe(const StepRecord& record) = 0;
  virtual const LearnerStats& stats() const = 0;
  virtual StoredTransitions stored() const = 0;
  // The parameters the policies act with (networks, or Q-tables for the tabular agents).
  virtual const Mlp& slow_actor() const = 0;
  virtual const Mlp& fast_actor() const = 0;
  virtual const Mlp& gate_network() const = 0;
  virtual void count_rejected() = 0;
  // The asynchronous mode's two halves of observe (run/async_learner.h), where the updates run
  // in a loop of their own: store the step without updating, and run one update. observe is
  // store, then update_once from start_steps on. By default both throw InvalidInput: the tabular
  // agents learn from each step itself, in observe.
  virtual void store(const StepRecord& record);
  virtual void update_once();
  // The checks of store on the record's values alone (dimensions, finite values), not on its
  // order: safe to call while another thread stores and updates. Throws InvalidInput.
  virtual void check_values(const StepRecord& record) const;
  // Replaces the parameters the policies act with (to evaluate saved weights; the critics and
  // optimiser state are not restored). Throws InvalidInput naming a shape that does not match.
  virtual void load(const Mlp& slow_actor, const Mlp& fast_actor, const Mlp& gate) = 0;
  std::uint64_t version() const { return stats().updates; }

  // A checkpoint's part: everything the learner needs to go on, but the replay buffers'
  // transitions, which the checkpoint store writes beside it from replay(). With kRefused (the
  // synchronous mode's) it is taken between episodes, throws InvalidInput inside one, and goes on
  // exactly as the learner would have. With kDropped (the asynchronous mode's, whose sims never
  // go back) it leaves out the episodes in progress: the learner restored takes each actor
  // group up at its next episode's start. restore expects a learner just built from the same
  // config, and throws InvalidInput naming what does not match.
  virtual void save(ArchiveWriter& out, OpenEpisodes open) const = 0;
  virtual void restore(ArchiveReader& in) = 0;
  // The replay buffers a checkpoint holds, by name (none for the tabular agents).
  virtual std::vector<NamedBuffer> replay() { return {}; }
  // Through which version each network above stays as it is now (each >= version()), so that
  // the graph sends a network again only once an update may have changed it. By default every
  // update may change every network.
  virtual ValidThrough valid_through() const { return {version(), version(), version()}; }
};

}  // namespace tla
