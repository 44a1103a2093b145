#include "tla_core/agents/td3.h"

#include <algorithm>
#include <string>

#include "tla_core/common/archive.h"
#include "tla_core/common/error.h"

namespace tla {

void Td3::save(ArchiveWriter& out) const {
  for (const Mlp* network : {&actor_, &actor_target_, &critic1_, &critic2_, &critic1_target_, &critic2_target_}) {
    network->save(out);
  }
  actor_optimizer_.save(out);
  critic1_optimizer_.save(out);
  critic2_optimizer_.save(out);
  out.i64(iterations_);
  out.f32(losses_.critic);
  out.f32(losses_.actor);
  out.string(noise_rng_.state());
}

void Td3::restore(ArchiveReader& in, const std::string& what) {
  actor_.restore(in, what + " actor");
  actor_target_.restore(in, what + " target actor");
  critic1_.restore(in, what + " critic 1");
  critic2_.restore(in, what + " critic 2");
  critic1_target_.restore(in, what + " target critic 1");
  critic2_target_.restore(in, what + " target critic 2");
  actor_optimizer_.restore(in, what + " actor optimiser");
  critic1_optimizer_.restore(in, what + " critic 1 optimiser");
  critic2_optimizer_.restore(in, what + " critic 2 optimiser");
  iterations_ = static_cast<long>(in.i64());
  losses_.critic = in.f32();
  losses_.actor = in.f32();
  try {
    noise_rng_.set_state(in.string());
  } catch (const InvalidInput& e) {
    in.fail(what + " target noise: " + e.what());
  }
}
namespace {

std::vector<int> sizes(int in, const std::vector<int>& hidden, int out) {
  std::vector<int> result{in};
  result.insert(result.end(), hidden.begin(), hidden.end());
  result.push_back(out);
  return result;
}

}  // namespace

void concat_rows(const Matrix& top, const Matrix& bottom, Matrix& out) {
  out.resize(top.rows() + bottom.rows(), top.cols());
  out.topRows(top.rows()) = top;
  out.bottomRows(bottom.rows()) = bottom;
}

Td3::Td3(int state_dim, int action_dim, float max_action, const Td3Config& config, Rng init_rng,
         Rng noise_rng)
    : config_(config),
      max_action_(max_action),
      noise_rng_(noise_rng),
      actor_(sizes(state_dim, config.hidden, action_dim), OutputActivation::kTanh, max_action),
      critic1_(sizes(state_dim + action_dim, config.hidden, 1), OutputActivation::kLinear),
      critic2_(sizes(state_dim + action_dim, config.hidden, 1), OutputActivation::kLinear) {
  actor_.init_uniform(init_rng);
  critic1_.init_uniform(init_rng);
  critic2_.init_uniform(init_rng);
  actor_target_ = actor_;
  critic1_target_ = critic1_;
  critic2_target_ = critic2_;
  const AdamConfig adam{config.learning_rate};
  actor_optimizer_ = Adam(actor_, adam);
  critic1_optimizer_ = Adam(critic1_, adam);
  critic2_optimizer_ = Adam(critic2_, adam);
  critic1_grads_ = critic1_.zero_gradients();
  critic2_grads_ = critic2_.zero_gradients();
  actor_grads_ = actor_.zero_gradients();
}

void Td3::check_target_actions(const TransitionBatch& batch, const Matrix& actions, const char* caller) const {
  if (actions.rows() == action_dim() && actions.cols() == batch.next_state.cols()) return;
  throw InvalidInput(std::string(caller) + ": expected target actions sized " + std::to_string(action_dim()) + "x" +
                     std::to_string(batch.next_state.cols()) + ", got " + std::to_string(actions.rows()) + "x" +
                     std::to_string(actions.cols()));
}

void Td3::target_actions(const TransitionBatch& batch, int half, Matrix& actions) {
  if (half != 0 && half != 1) throw InvalidInput("target_actions: expected half 0 or 1, got " + std::to_string(half));
  check_target_actions(batch, actions, "target_actions");
  const Eigen::Index n = batch.next_state.cols();
  const Eigen::Index begin = half == 0 ? 0 : n / 2;
  const Eigen::Index count = (half == 0 ? n / 2 : n) - begin;
  if (count == 0) return;
  const Matrix next_state = batch.next_state.middleCols(begin, count);
  actions.middleCols(begin, count) = actor_target_.forward(next_state, target_action_traces_[half]);
}

Matrix Td3::critic_target(const TransitionBatch& batch) {
  Matrix next_action(action_dim(), batch.next_state.cols());
  target_actions(batch, 0, next_action);
  target_actions(batch, 1, next_action);
  return critic_target(batch, std::move(next_action));
}

Matrix Td3::critic_target(const TransitionBatch& batch, Matrix next_action) {
  const int n = static_cast<int>(batch.state.cols());
  const float noise_scale = config_.policy_noise * max_action_;
  const float clip = config_.noise_clip * max_action_;
  for (Eigen::Index i = 0; i < next_action.size(); ++i) {
    const float noise = std::clamp(static_cast<float>(noise_rng_.normal()) * noise_scale, -clip, clip);
    next_action.data()[i] = std::clamp(next_action.data()[i] + noise, -max_action_, max_action_);
  }
  concat_rows(batch.next_state, next_action, joint_);
  const Matrix q1 = critic1_target_.forward(joint_, trace_a_);
  const Matrix q2 = critic2_target_.forward(joint_, trace_b_);
  Matrix target(1, n);
  target = batch.reward.array() + batch.not_done.array() * config_.discount * q1.cwiseMin(q2).array();
  return target;
}

void Td3::update(const TransitionBatch& batch) {
  begin_update(batch);
  update_critic(0);
  update_critic(1);
  update_actor();
  end_update();
}

void Td3::begin_update(const TransitionBatch& batch) { begin_update_with_target(batch, critic_target(batch)); }

void Td3::begin_update(const TransitionBatch& batch, const Matrix& actions) {
  check_target_actions(batch, actions, "begin_update");
  begin_update_with_target(batch, critic_target(batch, actions));
}

void Td3::begin_update_with_target(const TransitionBatch& batch, Matrix target) {
  ++iterations_;
  batch_ = &batch;
  target_ = std::move(target);
  concat_rows(batch.state, batch.action, joint_);  // both critics' input, read-only from here
}

// Critic loss: mse(Q1, y) + mse(Q2, y); each critic's gradient is its own term's.
void Td3::update_critic(int index) {
  if (index != 0 && index != 1) throw InvalidInput("update_critic: expected index 0 or 1");
  if (batch_ == nullptr) throw InvalidInput("update_critic: expected begin_update first");
  Mlp& critic = index == 0 ? critic1_ : critic2_;
  Mlp::Trace& trace = index == 0 ? trace_a_ : trace_b_;
  MlpGradients& grads = index == 0 ? critic1_grads_ : critic2_grads_;
  const float n = static_cast<float>(batch_->state.cols());
  const Matrix error = critic.forward(joint_, trace) - target_;
  squared_error_[index] = error.squaredNorm();
  critic.backward(trace, (2.0f / n) * error, &grads, nullptr);
  (index == 0 ? critic1_optimizer_ : critic2_optimizer_).step(critic, grads);
}

// Actor loss: -mean Q1(s, pi(s)); the gradient reaches the actor through the critic's input.
void Td3::update_actor() {
  if (batch_ == nullptr) throw InvalidInput("update_actor: expected begin_update first");
  if (!actor_due()) return;
  const TransitionBatch& batch = *batch_;
  const int n = static_cast<int>(batch.state.cols());
  const Matrix& action = actor_.forward(batch.state, trace_c_);
  concat_rows(batch.state, action, actor_joint_);
  const Matrix& q = critic1_.forward(actor_joint_, trace_a_);
  losses_.actor = -q.mean();
  Matrix joint_grad;
  critic1_.backward(trace_a_, Matrix::Constant(1, n, -1.0f / static_cast<float>(n)), nullptr,
                    &joint_grad);
  const Matrix action_grad = joint_grad.bottomRows(action.rows());
  actor_.backward(trace_c_, action_grad, &actor_grads_, nullptr);
  actor_optimizer_.step(actor_, actor_grads_);
}

void Td3::end_update() {
  if (batch_ == nullptr) throw InvalidInput("end_update: expected begin_update first");
  losses_.critic = (squared_error_[0] + squared_error_[1]) / static_cast<float>(batch_->state.cols());
  batch_ = nullptr;
  if (!actor_due()) return;
  critic1_target_.soft_update_from(critic1_, config_.polyak);
  critic2_target_.soft_update_from(critic2_, config_.polyak);
  actor_target_.soft_update_from(actor_, config_.polyak);
}

}  // namespace tla
