// The learner of the tabular agents for the gridworlds (Q-learning, extended-action Q-learning,
// tabular TLA): the same three learning streams as TLA (TransitionBuilder), each learned online
// with one Q-learning step per transition, in the order slow, gate, fast:
//   slow  Q_s(s, a_s)    += alpha (r_s + not_done * discount * max_a Q_s(s', a) - Q_s(s, a_s))
//   gate  Q_g(s, a_s, g) += alpha (r_g + not_done * discount * max_a Q_s(s', a) - Q_g(s, a_s, g))
//   fast  Q_f(s, a)      += alpha (r   + not_done * discount * max_a Q_f(s', a) - Q_f(s, a))
// (the gate bootstraps from the slow table, as TLA's gate bootstraps from the slow critic).
#pragma once

#include <memory>

#include "tla_core/envs/env.h"
#include "tla_core/tla/learner.h"
#include "tla_core/tla/record_sequence.h"

namespace tla {

struct TabularConfig {
  Layers layers;
  RewardConfig rewards;
  float learning_rate = 0.1f;  // alpha
  float discount = 0.99f;
  std::uint64_t start_steps = 0;
};

class TabularLearner final : public Learner {
 public:
  // `states` indexes observations (a gridworld); tables start at 0.
  TabularLearner(std::shared_ptr<const Env> states, const TabularConfig& config);

  void observe(const StepRecord& record) override;
  const LearnerStats& stats() const override { return stats_; }
  StoredTransitions stored() const override { return stored_; }
  const Mlp& slow_actor() const override { return slow_; }
  const Mlp& fast_actor() const override { return fast_; }
  const Mlp& gate_network() const override { return gate_; }
  void count_rejected() override { ++stats_.rejected; }
  void load(const Mlp& slow_actor, const Mlp& fast_actor, const Mlp& gate) override;
  void save(ArchiveWriter& out, OpenEpisodes open) const override;
  void restore(ArchiveReader& in) override;

 private:
  void validate(const StepRecord& record) const;

  std::shared_ptr<const Env> states_;
  TabularConfig config_;
  Mlp slow_;
  Mlp fast_;
  Mlp gate_;
  TransitionBuilder builder_;
  RecordSequence sequence_;
  LearnerStats stats_;
  StoredTransitions stored_;
};

}  // namespace tla
