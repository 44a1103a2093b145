#include "tla_core/envs/walker2d.h"

#include "mujoco_env_checks.h"

namespace tla {
namespace {

using namespace tla::testing;

TEST(Walker2d, SpecsMatchThePublishedTask) {
  Walker2d env;
  EXPECT_EQ(env.observation_spec().size(), 17);
  ASSERT_EQ(env.action_spec().size(), 6);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(env.model()->actuator_gear[6 * i], 100.0);
  EXPECT_DOUBLE_EQ(env.dt(), 0.008);
  EXPECT_EQ(env.model()->nq, 9);
  EXPECT_EQ(env.model()->nv, 9);
}

// Reference morphology (density 1000): torso r 0.05 over 0.4; each leg: thigh r 0.05 over 0.45,
// leg r 0.04 over 0.5, foot r 0.06 over 0.2; about 23.7 kg.
TEST(Walker2d, MassAndBodiesMatchTheMorphology) {
  Walker2d env;
  EXPECT_EQ(env.model()->nbody, 8);  // world, torso, 2 x (thigh, leg, foot)
  const double leg = capsule_mass(0.05, 0.45) + capsule_mass(0.04, 0.5) + capsule_mass(0.06, 0.2);
  EXPECT_NEAR(total_mass(env), capsule_mass(0.05, 0.4) + 2 * leg, 1e-3);
}

TEST(Walker2d, RewardFollowsItsTerms) {
  Walker2d env;
  env.reset(2);
  const double x_before = env.data()->qpos[0];
  const Vector action = Vector::Constant(6, 0.5f);
  const StepResult r = env.step(action);
  EXPECT_NEAR(r.reward, (env.data()->qpos[0] - x_before) / 0.008 + 1.0 - 1e-3 * 6 * 0.25, 1e-6);
  EXPECT_NEAR(r.observation[0], env.data()->qpos[1], 1e-6);
}

TEST(Walker2d, FallsUnderZeroTorqueAndTerminates) {
  Walker2d env;
  env.reset(0);
  StepResult r;
  int steps = 0;
  while (!r.terminal && steps < 1000) {
    r = env.step(zero_action(env));
    ++steps;
  }
  EXPECT_TRUE(r.terminal);
  EXPECT_LT(steps, 1000);
}

TEST(Walker2d, ResetNoiseSeedsAndBadActions) {
  Walker2d a, b;
  expect_uniform_reset_noise(a, 0.005);
  expect_seeded(a, b, 30);
  expect_rejects_bad_actions(a);
}

}  // namespace
}  // namespace tla
