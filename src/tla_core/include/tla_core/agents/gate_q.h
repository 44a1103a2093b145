// The switch's Q-network over (state, slow action) -> [keep slow, open fast].
// Its default target is the reference implementation's: bootstrap from the slow TD3's target
// critic, r + not_done * discount * Q1_slow'(s', pi_slow'(s')). The paper's variant (a DQN with
// its own Polyak-averaged target network, r + not_done * discount * max_g Q'(s', pi_slow'(s'), g))
// is an option.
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
};

class GateQ {
 public:
  static constexpr int kChoices = 2;

  GateQ(int state_dim, int action_dim, const GateConfig& config, Rng init_rng);

  // batch.action holds the slow action, batch.choice the gate choice.
  void update(const TransitionBatch& batch, const Td3& slow);
  Matrix target(const TransitionBatch& batch, const Td3& slow);

  const Mlp& network() const { return network_; }
  Mlp& mutable_network() { return network_; }
  float last_loss() const { return loss_; }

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
