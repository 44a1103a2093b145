// The learner of the network algorithms (TLA, TD3, TD3-EA, TempoRL): three replay buffers fed by
// the TransitionBuilder (and, for TempoRL's repeat network, the RepetitionBuilder), and from
// start_steps on one update of each agent the algorithm has (slow TD3, gate, fast TD3, in that
// order) per training step.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "tla_core/agents/gate_q.h"
#include "tla_core/agents/td3.h"
#include "tla_core/common/worker_thread.h"
#include "tla_core/replay/replay_buffer.h"
#include "tla_core/tla/learner.h"
#include "tla_core/tla/record_sequence.h"
#include "tla_core/tla/repetition_builder.h"
#include "tla_core/tla/transition_builder.h"

namespace tla {

class TlaLearner final : public Learner {
 public:
  TlaLearner(int state_dim, int action_dim, float max_action, const LearnerConfig& config,
             std::uint64_t seed);

  void observe(const StepRecord& record) override;
  void store(const StepRecord& record) override;
  void update_once() override;
  void check_values(const StepRecord& record) const override;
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
  void save(ArchiveWriter& out, OpenEpisodes open) const override;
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
  // One actor group's records in order, and the transitions they build.
  struct Stream {
    RecordSequence sequence;
    TransitionBuilder builder;
    RepetitionBuilder repetitions;
  };
  Stream& stream(std::uint32_t actor);
  std::vector<Stream> streams_;  // by actor; the first made at construction
  LearnerStats stats_;
  TransitionBatch slow_batch_;
  TransitionBatch fast_batch_;
  TransitionBatch gate_batch_;
  std::unique_ptr<WorkerThread> update_helper_;  // started by the first parallel update
};

}  // namespace tla
