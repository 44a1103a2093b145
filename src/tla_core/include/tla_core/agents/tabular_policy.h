// The tabular agents' policies for the gridworlds: epsilon-greedy over a Q-table row (ties at
// random while exploring, the lowest action in evaluation), uniformly random during warm-up,
// greedy in evaluation. The action is
// one value, the action's index. The env turns observations into table rows.
#pragma once

#include <memory>

#include "tla_core/agents/actor_policy.h"
#include "tla_core/agents/gate_policy.h"
#include "tla_core/envs/env.h"

namespace tla {

class TabularPolicy final : public Policy {
 public:
  TabularPolicy(std::shared_ptr<const Env> states, float epsilon, EpisodeRng rng);
  Vector act(const Mlp& q_table, const Observation& obs) override;

 private:
  std::shared_ptr<const Env> states_;
  int actions_;
  float epsilon_;
  EpisodeRng rng_;
};

// The tabular gate: a table over (state, held action) pairs, row state_index * actions + action,
// with the outputs [keep the slow action, open the fast layer].
class TabularGatePolicy final : public GateChooser {
 public:
  TabularGatePolicy(std::shared_ptr<const Env> states, float epsilon, EpisodeRng rng);
  GateChoice choose(const Mlp& gate_table, const Observation& obs, const Vector& held_action) override;

 private:
  std::shared_ptr<const Env> states_;
  int actions_;
  float epsilon_;
  EpisodeRng rng_;
};

// Row of the gate table for a state and an action index; throws InvalidInput for an action that
// is not an index in [0, actions).
int gate_row(const Env& states, const Vector& state, const Vector& action);

}  // namespace tla
