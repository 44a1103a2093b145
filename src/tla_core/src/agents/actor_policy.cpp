#include "tla_core/agents/actor_policy.h"

#include <algorithm>

namespace tla {

ActorPolicy::ActorPolicy(int action_dim, float max_action, float exploration_noise, Rng rng)
    : action_dim_(action_dim), max_action_(max_action), exploration_noise_(exploration_noise), rng_(rng) {}

Vector ActorPolicy::act(const Mlp& actor, const Vector& state, ActMode mode) {
  if (mode == ActMode::kWarmup) {
    Vector action(action_dim_);
    for (int i = 0; i < action_dim_; ++i) action[i] = static_cast<float>(rng_.uniform(-max_action_, max_action_));
    return action;
  }
  ++passes_;
  Vector action = actor.forward(state);
  if (mode == ActMode::kExplore) {
    const double stddev = static_cast<double>(max_action_) * exploration_noise_;
    for (int i = 0; i < action.size(); ++i) {
      action[i] = std::clamp(static_cast<float>(action[i] + rng_.normal(0.0, stddev)), -max_action_, max_action_);
    }
  }
  return action;
}

GatePolicy::GatePolicy(float epsilon, Rng rng) : epsilon_(epsilon), rng_(rng) {}

GateChoice GatePolicy::choose(const Mlp& gate_q, const Vector& state, const Vector& slow_action,
                              ActMode mode) {
  GateChoice choice;
  if (mode == ActMode::kWarmup) {
    choice.open = rng_.uniform_int(2) == 1;
    choice.explored = true;
    return choice;
  }
  Vector input(state.size() + slow_action.size());
  input << state, slow_action;
  choice.q_values = gate_q.forward(input);
  if (mode == ActMode::kExplore && rng_.uniform() < epsilon_) {
    choice.open = rng_.uniform_int(2) == 1;
    choice.explored = true;
  } else {
    choice.open = choice.q_values[1] > choice.q_values[0];
  }
  return choice;
}

}  // namespace tla
