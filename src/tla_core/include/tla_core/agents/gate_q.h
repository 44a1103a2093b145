// The switch's Q-network over (state, held action) -> one value per choice: TLA's gate
// [keep slow, open fast], or TempoRL's repeat lengths [1 step, 2 steps, ... J steps].
// Its default target is the reference implementation's: bootstrap from a TD3's target critic
// (TLA: the slow TD3; TempoRL: the action policy's), r + not_done * discount * Q1'(s', pi'(s')).
// For repeat lengths the reward is the discounted sum over the n steps and the discount is
// discount^n. The paper's variant for TLA (a DQN with its own Polyak-averaged target network,
// r + not_done * discount * max_g Q'(s', pi_slow'(s'), g)) is an option.
#pragma once

#include <string>

#include "tla_core/agents/td3.h"

namespace tla {

enum class GateTarget { kSlowCritic, kDqn };
GateTarget gate_target_from_string(const std::string& name);
std::string to_string(GateTarget target);

struct GateConfig {
  std::vector<int> hidden = {400, 300};
  float learning_rate = 3e-4f;
  float discount = 0.99f;
  float polyak = 0.005f;  // only for the DQN target network
  GateTarget target = GateTarget::kSlowCritic;
  int choices = 2;
  // TempoRL: choice c covers c + 1 steps, so its bootstrap is discounted by discount^(c + 1).
  bool discount_by_length = false;
};

class GateQ {
 public:
  GateQ(int state_dim, int action_dim, const GateConfig& config, Rng init_rng);

  // batch.action holds the held action, batch.choice the gate choice; `bootstrap` is the TD3
  // whose target networks value the next state.
  void update(const TransitionBatch& batch, const Td3& bootstrap);
  Matrix target(const TransitionBatch& batch, const Td3& bootstrap);
  int choices() const { return config_.choices; }

  const Mlp& network() const { return network_; }
  Mlp& mutable_network() { return network_; }
  float last_loss() const { return loss_; }
  // A checkpoint's copy: both networks, the optimiser and the last loss.
  void save(ArchiveWriter& out) const;
  void restore(ArchiveReader& in, const std::string& what);

 private:
  GateConfig config_;
  Mlp network_;
  Mlp target_network_;
  Adam optimizer_;
  float loss_ = 0.0f;
  Mlp::Trace trace_, target_trace_;
  MlpGradients grads_;
  Matrix joint_;
};

}  // namespace tla
