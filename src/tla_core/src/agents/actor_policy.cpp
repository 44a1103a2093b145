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

}  // namespace tla
