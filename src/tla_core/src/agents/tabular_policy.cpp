#include "tla_core/agents/tabular_policy.h"

#include <cmath>
#include <string>

#include "tla_core/agents/q_table.h"
#include "tla_core/common/error.h"

namespace tla {
namespace {

// Uniform over n during warm-up, epsilon-greedy while exploring, greedy in evaluation. While
// exploring, ties between the best values are broken at random: with all values starting at 0
// and every step costing 1, untried actions stay the best ones, which explores systematically
// and lets trials of different seeds differ. Evaluation takes the lowest of the best.
int epsilon_greedy(const Mlp& table, int row, int n, float epsilon, Rng& rng, ActMode mode, bool& explored) {
  explored = mode == ActMode::kWarmup || (mode == ActMode::kExplore && epsilon > 0 && rng.uniform() < epsilon);
  if (explored) return static_cast<int>(rng.uniform_int(static_cast<std::uint64_t>(n)));
  const int best = greedy_action(table, row);
  if (mode != ActMode::kExplore) return best;
  const auto values = table.weight(0).col(row);
  int ties = 0;
  for (int a = 0; a < n; ++a) ties += values[a] == values[best] ? 1 : 0;
  if (ties == 1) return best;
  auto pick = static_cast<int>(rng.uniform_int(static_cast<std::uint64_t>(ties)));
  for (int a = 0; a < n; ++a) {
    if (values[a] == values[best] && pick-- == 0) return a;
  }
  return best;
}

}  // namespace

int gate_row(const Env& states, const Vector& state, const Vector& action) {
  const int actions = states.discrete_actions();
  const bool index = action.size() == 1 && action[0] >= 0 && action[0] < actions && action[0] == std::floor(action[0]);
  if (!index) throw InvalidInput("action: expected one action index in [0, " + std::to_string(actions) + ")");
  return states.state_index(state) * actions + static_cast<int>(action[0]);
}

TabularPolicy::TabularPolicy(std::shared_ptr<const Env> states, float epsilon, EpisodeRng rng)
    : states_(std::move(states)), actions_(states_->discrete_actions()), epsilon_(epsilon), rng_(std::move(rng)) {}

Vector TabularPolicy::act(const Mlp& q_table, const Observation& obs) {
  const ActMode mode = obs.mode;
  const Vector& state = obs.state;
  Rng& rng = rng_.of(obs.episode, mode == ActMode::kEval);
  // Warm-up draws no row: the state need not be valid then, as for the network policies.
  const int row = mode == ActMode::kWarmup ? 0 : states_->state_index(state);
  bool explored = false;
  return Vector::Constant(1, static_cast<float>(epsilon_greedy(q_table, row, actions_, epsilon_, rng, mode, explored)));
}

TabularGatePolicy::TabularGatePolicy(std::shared_ptr<const Env> states, float epsilon, EpisodeRng rng)
    : states_(std::move(states)), actions_(states_->discrete_actions()), epsilon_(epsilon), rng_(std::move(rng)) {}

GateChoice TabularGatePolicy::choose(const Mlp& gate_table, const Observation& obs, const Vector& held_action) {
  const ActMode mode = obs.mode;
  const Vector& state = obs.state;
  Rng& rng = rng_.of(obs.episode, mode == ActMode::kEval);
  GateChoice choice;
  const int row = mode == ActMode::kWarmup ? 0 : gate_row(*states_, state, held_action);
  if (mode != ActMode::kWarmup) choice.q_values = gate_table.weight(0).col(row);
  choice.choice = epsilon_greedy(gate_table, row, 2, epsilon_, rng, mode, choice.explored);
  choice.open = choice.choice == 1;
  return choice;
}

}  // namespace tla
