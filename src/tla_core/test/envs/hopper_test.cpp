#include "tla_core/envs/hopper.h"

#include "mujoco_env_checks.h"

namespace tla {
namespace {

using namespace tla::testing;

TEST(Hopper, SpecsMatchThePublishedTask) {
  Hopper env;
  EXPECT_EQ(env.observation_spec().size(), 11);
  ASSERT_EQ(env.action_spec().size(), 3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_FLOAT_EQ(env.action_spec().low[i], -1.0f);
    EXPECT_FLOAT_EQ(env.action_spec().high[i], 1.0f);
    EXPECT_EQ(env.model()->actuator_gear[6 * i], 200.0);
  }
  EXPECT_DOUBLE_EQ(env.dt(), 0.008);  // 0.002 s RK4 x frame_skip 4
  EXPECT_EQ(env.model()->opt.integrator, mjINT_RK4);
  EXPECT_EQ(env.model()->nq, 6);
  EXPECT_EQ(env.model()->nv, 6);
}

// Reference morphology (capsules at density 1000): torso r 0.05 over 0.4, thigh r 0.05 over
// 0.45, leg r 0.04 over 0.5, foot r 0.06 over 0.39; about 15.8 kg in all.
TEST(Hopper, MassAndBodiesMatchTheMorphology) {
  Hopper env;
  EXPECT_EQ(env.model()->nbody, 5);  // world, torso, thigh, leg, foot
  const double expected =
      capsule_mass(0.05, 0.4) + capsule_mass(0.05, 0.45) + capsule_mass(0.04, 0.5) + capsule_mass(0.06, 0.39);
  EXPECT_NEAR(total_mass(env), expected, 1e-3);
}

TEST(Hopper, ObservationAndRewardFollowTheirTerms) {
  Hopper env;
  const Vector first = env.reset(4);
  EXPECT_NEAR(first[0], 1.25, 0.01);  // torso height (rootz) starts at 1.25
  const double x_before = env.data()->qpos[0];
  Vector action(3);
  action << 0.5f, -0.3f, 0.2f;
  const StepResult r = env.step(action);
  const mjData* d = env.data();
  const double expected = (d->qpos[0] - x_before) / 0.008 + 1.0 - 1e-3 * (0.25 + 0.09 + 0.04);
  EXPECT_NEAR(r.reward, expected, 1e-6);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(r.observation[i], d->qpos[i + 1], 1e-6);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(r.observation[5 + i], std::clamp(d->qvel[i], -10.0, 10.0), 1e-5);
}

TEST(Hopper, FallsUnderZeroTorqueAndTerminates) {
  Hopper env;
  env.reset(0);
  int steps = 0;
  StepResult r;
  while (!r.terminal && steps < 1000) {
    r = env.step(zero_action(env));
    ++steps;
  }
  EXPECT_TRUE(r.terminal);
  EXPECT_LT(steps, 1000);
  const double height = env.data()->qpos[1], angle = env.data()->qpos[2];
  EXPECT_TRUE(height <= 0.7 || std::abs(angle) >= 0.2);
}

TEST(Hopper, TimeLimitTruncatesWithoutTerminal) {
  Hopper env;
  env.reset(0);
  Eigen::VectorXd qpos(6), qvel = Eigen::VectorXd::Zero(6);
  qpos << 0.0, 1.25, 0.0, 0.0, 0.0, 0.0;
  StepResult r;
  for (int i = 0; i < 1000; ++i) {
    env.set_state(qpos, qvel);  // hold it up
    r = env.step(zero_action(env));
  }
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminal);
}

TEST(Hopper, ResetNoiseSeedsAndBadActions) {
  Hopper a, b;
  expect_uniform_reset_noise(a, 0.005);
  expect_seeded(a, b, 30);
  expect_rejects_bad_actions(a);
}

}  // namespace
}  // namespace tla
