#include "tla_core/agents/actor_policy.h"

#include <algorithm>

namespace tla {

ActorPolicy::ActorPolicy(int action_dim, float max_action, float exploration_noise, EpisodeRng rng)
    : action_dim_(action_dim), max_action_(max_action), exploration_noise_(exploration_noise), rng_(std::move(rng)) {}

Vector ActorPolicy::act(const Mlp& actor, const Observation& obs) {
  const ActMode mode = obs.mode;
  Rng& rng = rng_.of(obs.episode, mode == ActMode::kEval);
  if (mode == ActMode::kWarmup) {
    Vector action(action_dim_);
    for (int i = 0; i < action_dim_; ++i) action[i] = static_cast<float>(rng.uniform(-max_action_, max_action_));
    return action;
  }
  ++passes_;
  Vector action = actor.forward(obs.state);
  if (mode == ActMode::kExplore) {
    const double stddev = static_cast<double>(max_action_) * exploration_noise_;
    for (int i = 0; i < action.size(); ++i) {
      action[i] = std::clamp(static_cast<float>(action[i] + rng.normal(0.0, stddev)), -max_action_, max_action_);
    }
  }
  return action;
}

GatePolicy::GatePolicy(float epsilon, EpisodeRng rng, int choices)
    : epsilon_(epsilon), rng_(std::move(rng)), choices_(choices) {}

GateChoice GatePolicy::choose(const Mlp& gate_q, const Observation& obs, const Vector& held_action) {
  const ActMode mode = obs.mode;
  const Vector& state = obs.state;
  Rng& rng = rng_.of(obs.episode, mode == ActMode::kEval);
  GateChoice choice;
  if (mode == ActMode::kWarmup) {
    choice.choice = static_cast<int>(rng.uniform_int(static_cast<std::uint64_t>(choices_)));
    choice.open = choice.choice == 1;
    choice.explored = true;
    return choice;
  }
  Vector input(state.size() + held_action.size());
  input << state, held_action;
  choice.q_values = gate_q.forward(input);
  if (mode == ActMode::kExplore && rng.uniform() < epsilon_) {
    choice.choice = static_cast<int>(rng.uniform_int(static_cast<std::uint64_t>(choices_)));
    choice.explored = true;
  } else {
    int best = 0;
    for (int i = 1; i < choice.q_values.size(); ++i) {
      if (choice.q_values[i] > choice.q_values[best]) best = i;
    }
    choice.choice = best;
  }
  choice.open = choice.choice == 1;
  return choice;
}

}  // namespace tla
