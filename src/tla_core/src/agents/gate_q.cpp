#include "tla_core/agents/gate_q.h"

#include <cmath>
#include <string>

#include "tla_core/common/archive.h"
#include "tla_core/common/error.h"

namespace tla {

void GateQ::save(ArchiveWriter& out) const {
  network_.save(out);
  target_network_.save(out);
  optimizer_.save(out);
  out.f32(loss_);
}

void GateQ::restore(ArchiveReader& in, const std::string& what) {
  network_.restore(in, what + " network");
  target_network_.restore(in, what + " target network");
  optimizer_.restore(in, what + " optimiser");
  loss_ = in.f32();
}

GateTarget gate_target_from_string(const std::string& name) {
  if (name == "slow_critic") return GateTarget::kSlowCritic;
  if (name == "dqn") return GateTarget::kDqn;
  throw InvalidInput("gate_target: expected 'slow_critic' or 'dqn', got '" + name + "'");
}

std::string to_string(GateTarget target) {
  return target == GateTarget::kDqn ? "dqn" : "slow_critic";
}

GateQ::GateQ(int state_dim, int action_dim, const GateConfig& config, Rng init_rng)
    : config_(config) {
  if (config.choices < 2) throw InvalidInput("gate choices: expected >= 2, got " + std::to_string(config.choices));
  std::vector<int> sizes{state_dim + action_dim};
  sizes.insert(sizes.end(), config.hidden.begin(), config.hidden.end());
  sizes.push_back(config.choices);
  network_ = Mlp(sizes, OutputActivation::kLinear);
  network_.init_uniform(init_rng);
  target_network_ = network_;
  optimizer_ = Adam(network_, AdamConfig{config.learning_rate});
  grads_ = network_.zero_gradients();
}

Matrix GateQ::target(const TransitionBatch& batch, const Td3& bootstrap) {
  const Matrix next_action = bootstrap.actor_target().forward(batch.next_state, target_trace_);
  concat_rows(batch.next_state, next_action, joint_);
  Matrix next_value;
  if (config_.target == GateTarget::kSlowCritic) {
    next_value = bootstrap.critic1_target().forward(joint_, target_trace_);
  } else {
    next_value = target_network_.forward(joint_, target_trace_).colwise().maxCoeff();
  }
  if (!config_.discount_by_length) {
    Matrix result = batch.reward.array() + batch.not_done.array() * config_.discount * next_value.array();
    return result;
  }
  Matrix result(1, batch.reward.cols());
  for (Eigen::Index b = 0; b < result.cols(); ++b) {
    const float discount = std::pow(config_.discount, static_cast<float>(batch.choice[b] + 1));
    result(0, b) = batch.reward(0, b) + batch.not_done(0, b) * discount * next_value(0, b);
  }
  return result;
}

void GateQ::update(const TransitionBatch& batch, const Td3& bootstrap) {
  const int n = static_cast<int>(batch.state.cols());
  const Matrix y = target(batch, bootstrap);
  concat_rows(batch.state, batch.action, joint_);
  const Matrix& q = network_.forward(joint_, trace_);
  // MSE on the chosen output only; the other output gets no gradient.
  Matrix output_grad = Matrix::Zero(config_.choices, n);
  float loss = 0.0f;
  for (int b = 0; b < n; ++b) {
    const float diff = q(batch.choice[b], b) - y(0, b);
    loss += diff * diff;
    output_grad(batch.choice[b], b) = 2.0f * diff / static_cast<float>(n);
  }
  loss_ = loss / static_cast<float>(n);
  network_.backward(trace_, output_grad, &grads_, nullptr);
  optimizer_.step(network_, grads_);
  if (config_.target == GateTarget::kDqn) target_network_.soft_update_from(network_, config_.polyak);
}

}  // namespace tla
