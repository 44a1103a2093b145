#include "tla_core/envs/half_cheetah.h"

#include "mujoco_env_checks.h"

namespace tla {
namespace {

using namespace tla::testing;

TEST(HalfCheetah, SpecsMatchThePublishedTask) {
  HalfCheetah env;
  EXPECT_EQ(env.observation_spec().size(), 17);
  ASSERT_EQ(env.action_spec().size(), 6);
  const double gears[6] = {120, 90, 60, 120, 60, 30};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(env.model()->actuator_gear[6 * i], gears[i]);
  EXPECT_DOUBLE_EQ(env.dt(), 0.05);  // 0.01 s Euler x frame_skip 5
  EXPECT_EQ(env.model()->opt.integrator, mjINT_EULER);
}

// Reference morphology: 7 bodies (torso, back and front thigh, shin, foot) scaled to 14 kg.
TEST(HalfCheetah, MassAndBodiesMatchTheMorphology) {
  HalfCheetah env;
  EXPECT_EQ(env.model()->nbody, 8);  // world + 7
  EXPECT_NEAR(total_mass(env), 14.0, 1e-6);
}

TEST(HalfCheetah, RewardFollowsItsTermsAndNeverTerminates) {
  HalfCheetah env;
  env.reset(5);
  StepResult r;
  for (int i = 0; i < 1000; ++i) {
    const double x_before = env.data()->qpos[0];
    Vector action = Vector::Constant(6, i % 2 ? 1.0f : -1.0f);
    r = env.step(action);
    EXPECT_NEAR(r.reward, (env.data()->qpos[0] - x_before) / 0.05 - 0.1 * 6, 1e-6);
    if (i < 999) {
      ASSERT_FALSE(r.terminal);
      ASSERT_FALSE(r.truncated);
    }
  }
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminal);
}

TEST(HalfCheetah, ResetNoiseSeedsAndBadActions) {
  HalfCheetah a, b;
  expect_uniform_normal_reset_noise(a, 0.1, 0.1);
  expect_seeded(a, b, 30);
  expect_rejects_bad_actions(a);
}

}  // namespace
}  // namespace tla
