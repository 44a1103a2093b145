#include "tla_core/agents/gate_q.h"

#include <gtest/gtest.h>

namespace tla {
namespace {

TransitionBatch gate_batch() {
  TransitionBatch b;
  b.state = Matrix::Random(3, 4);
  b.action = Matrix::Random(1, 4);
  b.next_state = Matrix::Random(3, 4);
  b.reward.resize(1, 4);
  b.reward << -6.0f, 1.0f, 0.0f, 2.0f;
  b.not_done.resize(1, 4);
  b.not_done << 1.0f, 1.0f, 0.0f, 1.0f;
  b.choice = {1, 0, 1, 0};
  return b;
}

Td3Config small_td3() {
  Td3Config c;
  c.hidden = {8, 8};
  return c;
}

}  // namespace

TEST(GateQ, TargetBootstrapsFromTheSlowTargetCritic) {
  Td3 slow(3, 1, 2.0f, small_td3(), Rng(1), Rng(2));
  GateConfig config;
  config.hidden = {8, 8};
  GateQ gate(3, 1, config, Rng(3));
  const TransitionBatch batch = gate_batch();
  const Matrix y = gate.target(batch, slow);
  for (int i = 0; i < 4; ++i) {
    const Vector s = batch.next_state.col(i);
    const Vector a = slow.actor_target().forward(s);
    Vector in(4);
    in << s, a;
    const float q = slow.critic1_target().forward(in)[0];
    EXPECT_NEAR(y(0, i), batch.reward(0, i) + batch.not_done(0, i) * 0.99f * q, 1e-5);
  }
}

TEST(GateQ, DqnTargetUsesItsOwnTargetNetwork) {
  Td3 slow(3, 1, 2.0f, small_td3(), Rng(1), Rng(2));
  GateConfig config;
  config.hidden = {8, 8};
  config.target = GateTarget::kDqn;
  GateQ gate(3, 1, config, Rng(3));
  const TransitionBatch batch = gate_batch();
  const Matrix y = gate.target(batch, slow);
  for (int i = 0; i < 4; ++i) {
    const Vector s = batch.next_state.col(i);
    Vector in(4);
    in << s, slow.actor_target().forward(s);
    // Before any update the target network equals the network.
    const float q = gate.network().forward(in).maxCoeff();
    EXPECT_NEAR(y(0, i), batch.reward(0, i) + batch.not_done(0, i) * 0.99f * q, 1e-5);
  }
}

TEST(GateQ, UpdateMovesTheChosenOutputTowardsTheTarget) {
  Td3 slow(3, 1, 2.0f, small_td3(), Rng(1), Rng(2));
  GateConfig config;
  config.hidden = {32, 32};
  config.learning_rate = 1e-3f;
  GateQ gate(3, 1, config, Rng(3));
  TransitionBatch batch = gate_batch();
  batch.not_done.setZero();
  gate.update(batch, slow);
  const float first = gate.last_loss();
  for (int i = 0; i < 2000; ++i) gate.update(batch, slow);
  EXPECT_LT(gate.last_loss(), 0.01f * first);
  Vector in(4);
  in << batch.state.col(0), batch.action.col(0);
  EXPECT_NEAR(gate.network().forward(in)[1], -6.0f, 0.3f);  // choice 1 learned its reward
}

}  // namespace tla
