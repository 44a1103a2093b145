// How an actor network is turned into actions: uniform random during warm-up, the actor's
// action plus Gaussian exploration noise (clipped to the bounds) while training, the actor's
// action alone in evaluation. Owns the random streams of one policy (slow or fast), one per
// episode (common/rng.h's EpisodeRng).
#pragma once

#include "tla_core/common/observation.h"
#include "tla_core/common/rng.h"
#include "tla_core/nn/mlp.h"

namespace tla {

// What the slow and fast layers share, networks and tables alike: an action from a state with
// the layer's current parameters.
class Policy {
 public:
  virtual ~Policy() = default;
  // The action for obs.state in obs.mode, drawing from obs.episode's stream.
  virtual Vector act(const Mlp& parameters, const Observation& obs) = 0;
};

class ActorPolicy final : public Policy {
 public:
  ActorPolicy(int action_dim, float max_action, float exploration_noise, EpisodeRng rng);
  Vector act(const Mlp& actor, const Observation& obs) override;
  // Forward passes this policy actually ran (warm-up draws run none).
  std::uint64_t passes() const { return passes_; }

 private:
  int action_dim_;
  float max_action_;
  float exploration_noise_;
  EpisodeRng rng_;
  std::uint64_t passes_ = 0;
};

}  // namespace tla
