#include "tla_core/envs/inverted_pendulum.h"

#include "mujoco_env_checks.h"

namespace tla {
namespace {

using namespace tla::testing;

TEST(InvertedPendulum, SpecsMatchThePublishedTask) {
  InvertedPendulum env;
  EXPECT_EQ(env.observation_spec().size(), 4);
  ASSERT_EQ(env.action_spec().size(), 1);
  EXPECT_FLOAT_EQ(env.action_spec().low[0], -3.0f);
  EXPECT_FLOAT_EQ(env.action_spec().high[0], 3.0f);
  EXPECT_DOUBLE_EQ(env.dt(), 0.04);  // 0.02 s RK4 x frame_skip 2
  EXPECT_EQ(env.model()->opt.integrator, mjINT_RK4);
  EXPECT_EQ(env.model()->actuator_gear[0], 100.0);
  EXPECT_EQ(env.max_episode_steps(), 1000);
}

// Reference morphology: a cart capsule r 0.1 over 0.2 and a pole capsule r 0.049 over 0.6.
TEST(InvertedPendulum, MassAndBodiesMatchTheMorphology) {
  InvertedPendulum env;
  EXPECT_EQ(env.model()->nbody, 3);  // world, cart, pole
  EXPECT_NEAR(total_mass(env), capsule_mass(0.1, 0.2) + capsule_mass(0.049, 0.6), 1e-3);
}

TEST(InvertedPendulum, RewardsOnePerStepAndEndsWhenThePoleFalls) {
  InvertedPendulum env;
  env.reset(0);
  StepResult r = env.step(zero_action(env));
  EXPECT_DOUBLE_EQ(r.reward, 1.0);
  EXPECT_FALSE(r.terminal);
  env.set_state(Eigen::Vector2d(0.0, 0.25), Eigen::Vector2d::Zero());
  r = env.step(zero_action(env));
  EXPECT_TRUE(r.terminal);
  EXPECT_FALSE(r.truncated);
}

TEST(InvertedPendulum, TimeLimitTruncatesWithoutTerminal) {
  InvertedPendulum env;
  env.reset(0);
  StepResult r;
  for (int i = 0; i < 1000; ++i) {
    env.set_state(Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());  // keep it upright
    r = env.step(zero_action(env));
  }
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminal);
}

TEST(InvertedPendulum, ResetNoiseSeedsAndBadActions) {
  InvertedPendulum a, b;
  expect_uniform_reset_noise(a, 0.01);
  expect_seeded(a, b, 20);
  expect_rejects_bad_actions(a);
}

}  // namespace
}  // namespace tla
