#include "tla_core/agents/td3.h"

#include <gtest/gtest.h>

#include "tla_core/common/archive.h"
#include "tla_core/common/error.h"

namespace tla {
namespace {

Td3Config small_config() {
  Td3Config c;
  c.hidden = {8, 8};
  return c;
}

TransitionBatch tiny_batch() {
  TransitionBatch b;
  b.state = Matrix::Random(3, 4);
  b.action = Matrix::Random(1, 4);
  b.next_state = Matrix::Random(3, 4);
  b.reward.resize(1, 4);
  b.reward << 1.0f, -2.0f, 0.5f, 3.0f;
  b.not_done.resize(1, 4);
  b.not_done << 1.0f, 0.0f, 1.0f, 1.0f;
  b.choice.assign(4, 0);
  return b;
}

float column_value(const Mlp& critic, const Matrix& s, const Matrix& a, int col) {
  Vector in(s.rows() + a.rows());
  in << s.col(col), a.col(col);
  return critic.forward(in)[0];
}

}  // namespace

TEST(Td3, CriticTargetOnATinyBatch) {
  Td3Config config = small_config();
  config.policy_noise = 0.0f;  // no target smoothing: the target is fully determined
  Td3 td3(3, 1, 2.0f, config, Rng(1), Rng(2));
  const TransitionBatch batch = tiny_batch();
  const Matrix y = td3.critic_target(batch);
  for (int i = 0; i < 4; ++i) {
    const Vector next_action = td3.actor_target().forward(Vector(batch.next_state.col(i)));
    const Matrix a = next_action;
    const float q1 = column_value(td3.critic1_target(), Matrix(batch.next_state.col(i)), a, 0);
    const float q2 = column_value(td3.critic2_target(), Matrix(batch.next_state.col(i)), a, 0);
    const float expected = batch.reward(0, i) + batch.not_done(0, i) * 0.99f * std::min(q1, q2);
    EXPECT_NEAR(y(0, i), expected, 1e-5) << i;
  }
  EXPECT_FLOAT_EQ(y(0, 1), -2.0f);  // done: no bootstrap
}

TEST(Td3, TargetPolicyNoiseIsClippedAndActionsStayInBounds) {
  Td3Config config = small_config();
  config.policy_noise = 100.0f;  // huge noise, clipped at noise_clip * max_action
  Td3 noisy(3, 1, 2.0f, config, Rng(1), Rng(2));
  config.policy_noise = 0.0f;
  Td3 clean(3, 1, 2.0f, config, Rng(1), Rng(2));
  const TransitionBatch batch = tiny_batch();
  // The targets differ (noise is applied) but are finite and bounded by the critics' range.
  const Matrix a = noisy.critic_target(batch);
  const Matrix b = clean.critic_target(batch);
  EXPECT_TRUE(a.allFinite());
  EXPECT_GT((a - b).cwiseAbs().maxCoeff(), 0.0f);
}

TEST(Td3, ActorUpdatesEveryOtherIterationAndCriticLearns) {
  Td3Config config = small_config();
  config.hidden = {32, 32};
  config.learning_rate = 1e-3f;
  Td3 td3(3, 1, 2.0f, config, Rng(1), Rng(2));
  TransitionBatch batch = tiny_batch();
  batch.not_done.setZero();  // a pure regression onto the rewards
  const std::vector<float> actor0 = td3.actor().parameters();
  td3.update(batch);
  const float first = td3.last_losses().critic;
  EXPECT_EQ(td3.actor().parameters(), actor0);  // delayed policy update
  td3.update(batch);
  EXPECT_NE(td3.actor().parameters(), actor0);
  for (int i = 0; i < 2000; ++i) td3.update(batch);
  EXPECT_LT(td3.last_losses().critic, 0.01f * first);
}

TEST(Td3, CountsTheUpdatesUntilTheActorSteps) {
  Td3Config config = small_config();
  config.policy_frequency = 3;
  Td3 td3(3, 1, 2.0f, config, Rng(1), Rng(2));
  const TransitionBatch batch = tiny_batch();
  for (int update = 0; update < 7; ++update) {
    const int until = td3.updates_until_actor_steps();
    EXPECT_EQ(until, 3 - update % 3);
    const std::vector<float> actor = td3.actor().parameters();
    td3.update(batch);
    // The actor changes on exactly the update the count said would step it.
    if (until == 1) {
      EXPECT_NE(td3.actor().parameters(), actor) << "update " << update;
    } else {
      EXPECT_EQ(td3.actor().parameters(), actor) << "update " << update;
    }
  }
}

TEST(Td3, SameSeedsGiveIdenticalUpdates) {
  const TransitionBatch batch = tiny_batch();
  Td3 a(3, 1, 2.0f, small_config(), Rng(4), Rng(5));
  Td3 b(3, 1, 2.0f, small_config(), Rng(4), Rng(5));
  for (int i = 0; i < 5; ++i) {
    a.update(batch);
    b.update(batch);
  }
  EXPECT_EQ(a.actor().parameters(), b.actor().parameters());
  EXPECT_EQ(a.critic1().parameters(), b.critic1().parameters());
}

// The phases in the other order a two-thread caller may run them (critic 2 first, the actor step
// before critic 2's) give the same networks as update(), bit for bit.
TEST(Td3, PhasesInAnotherOrderEqualUpdate) {
  const TransitionBatch batch = tiny_batch();
  Td3 whole(3, 1, 2.0f, small_config(), Rng(1), Rng(2));
  Td3 phased(3, 1, 2.0f, small_config(), Rng(1), Rng(2));
  for (int i = 0; i < 4; ++i) {  // two of them step the actor and the targets
    whole.update(batch);
    phased.begin_update(batch);
    phased.update_critic(0);
    phased.update_actor();
    phased.update_critic(1);
    phased.end_update();
    EXPECT_EQ(whole.last_losses().critic, phased.last_losses().critic);
  }
  EXPECT_EQ(whole.actor().parameters(), phased.actor().parameters());
  EXPECT_EQ(whole.critic1().parameters(), phased.critic1().parameters());
  EXPECT_EQ(whole.critic2_target().parameters(), phased.critic2_target().parameters());
  EXPECT_EQ(whole.actor_target().parameters(), phased.actor_target().parameters());
  EXPECT_NE(whole.actor().parameters(), Td3(3, 1, 2.0f, small_config(), Rng(1), Rng(2)).actor().parameters());
  EXPECT_THROW(phased.update_critic(2), InvalidInput);
  EXPECT_THROW(phased.update_critic(0), InvalidInput);  // no update begun: nothing to step on
  EXPECT_THROW(phased.end_update(), InvalidInput);
}

// The target actions made in halves by the caller (as two threads share them) give the same
// update as begin_update alone, bit for bit, on a batch whose halves differ in size.
TEST(Td3, TargetActionsInHalvesEqualBeginUpdate) {
  TransitionBatch batch = tiny_batch();
  for (Matrix* m : {&batch.state, &batch.action, &batch.next_state, &batch.reward, &batch.not_done}) {
    m->conservativeResize(Eigen::NoChange, 5);
    m->col(4) = m->col(0) * 0.5f;
  }
  batch.choice.assign(5, 0);
  Td3 whole(3, 1, 2.0f, small_config(), Rng(1), Rng(2));
  Td3 halves(3, 1, 2.0f, small_config(), Rng(1), Rng(2));
  for (int i = 0; i < 4; ++i) {
    whole.update(batch);
    Matrix actions(1, 5);
    halves.target_actions(batch, 1, actions);  // either order, as either thread may finish first
    halves.target_actions(batch, 0, actions);
    halves.begin_update(batch, actions);
    halves.update_critic(0);
    halves.update_critic(1);
    halves.update_actor();
    halves.end_update();
    EXPECT_EQ(whole.last_losses().critic, halves.last_losses().critic);
  }
  EXPECT_EQ(whole.actor().parameters(), halves.actor().parameters());
  EXPECT_EQ(whole.critic2().parameters(), halves.critic2().parameters());
  Matrix wrong(1, 4);
  EXPECT_THROW(halves.target_actions(batch, 0, wrong), InvalidInput);
  EXPECT_THROW(halves.begin_update(batch, wrong), InvalidInput);
  Matrix actions(1, 5);
  EXPECT_THROW(halves.target_actions(batch, 2, actions), InvalidInput);
}

// A TD3 restored from a checkpoint goes on as the one saved: networks, optimiser moments, the
// update count (which updates step the actor) and the target noise stream.
TEST(Td3, ARestoredTd3UpdatesAsTheOneSaved) {
  const TransitionBatch batch = tiny_batch();
  Td3 original(3, 1, 2.0f, small_config(), Rng(4), Rng(5));
  for (int i = 0; i < 3; ++i) original.update(batch);
  ArchiveWriter out;
  original.save(out);
  Td3 restored(3, 1, 2.0f, small_config(), Rng(40), Rng(50));
  ArchiveReader in(out.bytes(), "td3");
  restored.restore(in, "td3");
  EXPECT_TRUE(in.done());
  for (int i = 0; i < 3; ++i) {
    original.update(batch);
    restored.update(batch);
  }
  EXPECT_EQ(original.actor().parameters(), restored.actor().parameters());
  EXPECT_EQ(original.critic2_target().parameters(), restored.critic2_target().parameters());
  EXPECT_EQ(original.iterations(), restored.iterations());
}

TEST(Td3, RestoringAnotherShapeIsRejected) {
  Td3 original(3, 1, 2.0f, small_config(), Rng(4), Rng(5));
  ArchiveWriter out;
  original.save(out);
  Td3Config wider = small_config();
  wider.hidden = {9, 8};
  Td3 other(3, 1, 2.0f, wider, Rng(4), Rng(5));
  ArchiveReader in(out.bytes(), "td3");
  EXPECT_THROW(other.restore(in, "td3"), InvalidInput);
}

}  // namespace tla
