#include "tla_core/envs/inverted_double_pendulum.h"

#include "mujoco_env_checks.h"

namespace tla {
namespace {

using namespace tla::testing;

TEST(InvertedDoublePendulum, SpecsMatchThePublishedTask) {
  InvertedDoublePendulum env;
  EXPECT_EQ(env.observation_spec().size(), 11);
  ASSERT_EQ(env.action_spec().size(), 1);
  EXPECT_FLOAT_EQ(env.action_spec().low[0], -1.0f);
  EXPECT_FLOAT_EQ(env.action_spec().high[0], 1.0f);
  EXPECT_DOUBLE_EQ(env.dt(), 0.05);  // 0.01 s RK4 x frame_skip 5
  EXPECT_EQ(env.model()->actuator_gear[0], 500.0);
}

// Reference morphology: cart capsule r 0.1 over 0.2, two pole capsules r 0.045 over 0.6.
TEST(InvertedDoublePendulum, MassAndBodiesMatchTheMorphology) {
  InvertedDoublePendulum env;
  EXPECT_EQ(env.model()->nbody, 4);  // world, cart, pole, pole2
  EXPECT_NEAR(total_mass(env), capsule_mass(0.1, 0.2) + 2 * capsule_mass(0.045, 0.6), 1e-3);
}

TEST(InvertedDoublePendulum, ObservationAndRewardFollowTheirTerms) {
  InvertedDoublePendulum env;
  env.reset(0);
  const StepResult r = env.step(Vector::Constant(1, 0.2f));
  const mjData* d = env.data();
  EXPECT_NEAR(r.observation[0], d->qpos[0], 1e-6);
  EXPECT_NEAR(r.observation[1], std::sin(d->qpos[1]), 1e-6);
  EXPECT_NEAR(r.observation[4], std::cos(d->qpos[2]), 1e-6);
  EXPECT_NEAR(r.observation[6], d->qvel[1], 1e-5);
  const int tip = mj_name2id(env.model(), mjOBJ_SITE, "tip");
  const double x = d->site_xpos[3 * tip], y = d->site_xpos[3 * tip + 2];
  EXPECT_NEAR(y, 1.2, 0.1);  // two 0.6 poles, nearly upright
  const double expected =
      10.0 - (0.01 * x * x + (y - 2.0) * (y - 2.0)) - (1e-3 * d->qvel[1] * d->qvel[1] + 5e-3 * d->qvel[2] * d->qvel[2]);
  EXPECT_NEAR(r.reward, expected, 1e-9);
}

TEST(InvertedDoublePendulum, EndsWhenTheTipFallsBelowOne) {
  InvertedDoublePendulum env;
  env.reset(0);
  Eigen::Vector3d qpos(0.0, 1.2, 0.0);  // tilted by 1.2 rad: tip height 1.2 cos(1.2) < 1
  env.set_state(qpos, Eigen::Vector3d::Zero());
  const StepResult r = env.step(Vector::Zero(1));
  EXPECT_TRUE(r.terminal);
}

TEST(InvertedDoublePendulum, ResetNoiseSeedsAndBadActions) {
  InvertedDoublePendulum a, b;
  expect_uniform_normal_reset_noise(a, 0.1, 0.1);
  expect_seeded(a, b, 20);
  expect_rejects_bad_actions(a);
}

}  // namespace
}  // namespace tla
