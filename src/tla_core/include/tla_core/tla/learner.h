// The learner of every algorithm: three replay buffers fed by the TransitionBuilder (and, for
// TempoRL's repeat network, the RepetitionBuilder), and from start_steps on one update of each
// agent the algorithm has (slow TD3, gate, fast TD3, in that order) per training step.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "tla_core/agents/gate_q.h"
#include "tla_core/agents/td3.h"
#include "tla_core/common/worker_thread.h"
#include "tla_core/replay/replay_buffer.h"
#include "tla_core/tla/algorithm.h"
#include "tla_core/tla/repetition_builder.h"
#include "tla_core/tla/transition_builder.h"

namespace tla {

class ArchiveReader;
class ArchiveWriter;

struct LearnerConfig {
  Layers layers;  // which agents learn (and keep a replay buffer)
  // TempoRL: the gate learns repeat lengths 1..gate.choices from the RepetitionBuilder's
  // sub-segments and bootstraps from the fast TD3.
  bool gate_chooses_repeat = false;
  Td3Config td3;
  GateConfig gate;
  RewardConfig rewards;
  int batch_size = 256;
  // Spread each step's updates over two threads (TlaLearner::update). Each phase that runs
  // beside another owns its data and random streams, so the results are the same bit for bit
  // as one after the other.
  bool parallel_updates = true;
  std::size_t replay_capacity = 1000000;
  std::uint64_t start_steps = 1000;
};

struct LearnerStats {
  std::uint64_t transitions = 0;
  std::uint64_t updates = 0;
  std::uint64_t rejected = 0;
  Td3Losses slow;
  Td3Losses fast;
  float gate_loss = 0.0f;
  // Wall time spent in the updates, summed: with a run's wall time it tells the learning from
  // everything around it.
  double update_seconds = 0.0;

  void save(ArchiveWriter& out) const;
  void restore(ArchiveReader& in);
};

// Where a span of a run went, for the logs: "21.25 ms per step: updates 20.18 ms each, the rest
// 1.07 ms per step". The span runs from the learner's stats `since` (default: the run's start)
// to `now`, over wall_seconds.
std::string format_step_time(const LearnerStats& now, double wall_seconds, const LearnerStats& since = {});

// Transitions held for each agent (replay buffer sizes, or transitions seen by a tabular agent).
struct StoredTransitions {
  std::size_t slow = 0;
  std::size_t fast = 0;
  std::size_t gate = 0;
};

// Per network the policies act with: the last learner version through which it stays as it is.
struct ValidThrough {
  std::uint64_t slow = 0;
  std::uint64_t fast = 0;
  std::uint64_t gate = 0;
};

// What the trainer and the learner node need of any algorithm's learner.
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
  // Replaces the parameters the policies act with (to evaluate saved weights; the critics and
  // optimiser state are not restored). Throws InvalidInput naming a shape that does not match.
  virtual void load(const Mlp& slow_actor, const Mlp& fast_actor, const Mlp& gate) = 0;
  std::uint64_t version() const { return stats().updates; }

  // A checkpoint's part, taken between episodes (throws InvalidInput inside one): everything the
  // learner needs to go on exactly as it would have, but the replay buffers' transitions, which
  // the checkpoint store writes beside it from replay(). restore expects a learner just built
  // from the same config, and throws InvalidInput naming what does not match.
  virtual void save(ArchiveWriter& out) const = 0;
  virtual void restore(ArchiveReader& in) = 0;
  // The replay buffers a checkpoint holds, by name (none for the tabular agents).
  virtual std::vector<NamedBuffer> replay() { return {}; }
  // Through which version each network above stays as it is now (each >= version()), so that
  // the graph sends a network again only once an update may have changed it. By default every
  // update may change every network.
  virtual ValidThrough valid_through() const { return {version(), version(), version()}; }

  // The weights version the policies use at a training step in sync mode: updates done after
  // total_steps training steps.
  static std::uint64_t expected_version(std::uint64_t total_steps, std::uint64_t start_steps);
};

// Checks a record's sequence against the last one accepted (nothing lost, repeated or stale).
class RecordSequence {
 public:
  // Throws InvalidInput naming the field if the record does not follow the last accepted one.
  void check(const StepRecord& record) const;
  void accept(const StepRecord& record);
  void save(ArchiveWriter& out) const;
  void restore(ArchiveReader& in);

 private:
  bool has_last_ = false;
  std::uint64_t last_episode_ = 0;
  int last_step_ = 0;
  bool last_ended_ = true;
  std::uint64_t last_total_step_ = 0;
};

// Throws InvalidInput unless v has `expected` finite values (the message names `field`).
void check_vector(const Vector& v, int expected, const char* field);
// Copies source's parameters into target; throws InvalidInput (naming `agent`) unless the layer
// sizes match.
void copy_parameters(const Mlp& source, Mlp& target, const char* agent);

class TlaLearner final : public Learner {
 public:
  TlaLearner(int state_dim, int action_dim, float max_action, const LearnerConfig& config,
             std::uint64_t seed);

  void observe(const StepRecord& record) override;
  const LearnerStats& stats() const override { return stats_; }
  StoredTransitions stored() const override {
    return StoredTransitions{slow_buffer_.size(), fast_buffer_.size(), gate_buffer_.size()};
  }
  const Mlp& slow_actor() const override { return slow_.actor(); }
  const Mlp& fast_actor() const override { return fast_.actor(); }
  const Mlp& gate_network() const override { return gate_.network(); }
  void count_rejected() override { ++stats_.rejected; }
  void load(const Mlp& slow_actor, const Mlp& fast_actor, const Mlp& gate) override;
  // A TD3 steps its actor on every policy_frequency-th update only, and a network whose agent
  // does not learn never changes. Counted as if every update to come steps every agent that
  // learns; one that skips an update (an empty buffer) only makes the count short, never long.
  ValidThrough valid_through() const override;
  const ReplayBuffer& slow_buffer() const { return slow_buffer_; }
  const ReplayBuffer& fast_buffer() const { return fast_buffer_; }
  const ReplayBuffer& gate_buffer() const { return gate_buffer_; }
  void save(ArchiveWriter& out) const override;
  void restore(ArchiveReader& in) override;
  // The buffers of the agents that learn.
  std::vector<NamedBuffer> replay() override;

 private:
  void validate(const StepRecord& record) const;
  // This step's update of each agent that learns (config_.parallel_updates: on two threads).
  void update();

  int state_dim_;
  int action_dim_;
  LearnerConfig config_;
  Td3 slow_;
  Td3 fast_;
  GateQ gate_;
  ReplayBuffer slow_buffer_;
  ReplayBuffer fast_buffer_;
  ReplayBuffer gate_buffer_;
  Rng slow_sampler_;
  Rng fast_sampler_;
  Rng gate_sampler_;
  TransitionBuilder builder_;
  RepetitionBuilder repetitions_;
  LearnerStats stats_;
  RecordSequence sequence_;
  TransitionBatch slow_batch_;
  TransitionBatch fast_batch_;
  TransitionBatch gate_batch_;
  std::unique_ptr<WorkerThread> update_helper_;  // started by the first parallel update
};

}  // namespace tla
