#include "tla_core/envs/ant.h"

#include "mujoco_env_checks.h"
#include "tla_core/envs/registry.h"

namespace tla {
namespace {

using namespace tla::testing;

TEST(Ant, SpecsMatchThePublishedTask) {
  Ant env;
  EXPECT_EQ(env.observation_spec().size(), 111);  // 13 qpos + 14 qvel + 14 bodies x 6 forces
  ASSERT_EQ(env.action_spec().size(), 8);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(env.model()->actuator_gear[6 * i], 150.0);
  EXPECT_DOUBLE_EQ(env.dt(), 0.05);
  EXPECT_EQ(env.model()->nq, 15);
  EXPECT_EQ(env.model()->nv, 14);
}

// Reference morphology at density 5: torso sphere r 0.25; per leg two capsules r 0.08 over
// 0.2·sqrt(2) and one over 0.4·sqrt(2); about 0.91 kg in all.
TEST(Ant, MassAndBodiesMatchTheMorphology) {
  Ant env;
  EXPECT_EQ(env.model()->nbody, 14);
  const double density_ratio = 5.0 / 1000.0;
  const double sphere = 5.0 * 4.0 / 3.0 * M_PI * 0.25 * 0.25 * 0.25;
  const double leg = density_ratio * (2 * capsule_mass(0.08, 0.2 * std::sqrt(2.0)) + capsule_mass(0.08, 0.4 * std::sqrt(2.0)));
  EXPECT_NEAR(total_mass(env), sphere + 4 * leg, 1e-6);
}

TEST(Ant, ContactForcesAreRealWhenTheLegsTouchTheFloor) {
  Ant env;
  env.reset(0);
  StepResult r;
  for (int i = 0; i < 20; ++i) r = env.step(zero_action(env));  // it drops onto its legs
  double force = 0.0;
  for (int i = 27; i < 111; ++i) force += std::abs(r.observation[i]);
  EXPECT_GT(force, 0.1);
}

// As Gym 0.21 on mujoco-py 2.x gave them (the paper's likely Ant): zero in the observation and
// no contact cost, the same motion otherwise.
TEST(Ant, ZeroContactForcesStayZeroAndCostNothing) {
  Ant real;
  Ant zero(true);
  real.reset(0);
  zero.reset(0);
  StepResult a, b;
  for (int i = 0; i < 20; ++i) {
    a = real.step(zero_action(real));
    b = zero.step(zero_action(zero));
  }
  for (int i = 27; i < 111; ++i) EXPECT_EQ(b.observation[i], 0.0f) << i;
  EXPECT_EQ(b.observation.head(27), a.observation.head(27));  // the forces only show, they push nothing
  double contact = 0.0;
  for (int i = 27; i < 111; ++i) contact += static_cast<double>(a.observation[i]) * a.observation[i];
  EXPECT_GT(contact, 0.0);
  EXPECT_NEAR(b.reward - a.reward, 0.5e-3 * contact, 1e-6);
  const auto from_config = make_env("Ant-v2", EnvOptions{true});
  from_config->reset(0);
  for (int i = 0; i < 20; ++i) b = from_config->step(zero_action(*from_config));
  for (int i = 27; i < 111; ++i) EXPECT_EQ(b.observation[i], 0.0f) << i;
}

TEST(Ant, RewardFollowsItsTerms) {
  Ant env;
  env.reset(1);
  for (int i = 0; i < 20; ++i) env.step(zero_action(env));
  const int torso = mj_name2id(env.model(), mjOBJ_BODY, "torso");
  const double x_before = env.data()->xpos[3 * torso];
  const Vector action = Vector::Constant(8, 0.5f);
  const StepResult r = env.step(action);
  double contact = 0.0;
  for (int i = 27; i < 111; ++i) contact += static_cast<double>(r.observation[i]) * r.observation[i];
  const double expected = (env.data()->xpos[3 * torso] - x_before) / 0.05 - 0.5 * 8 * 0.25 - 0.5e-3 * contact + 1.0;
  EXPECT_NEAR(r.reward, expected, 1e-5);
}

TEST(Ant, EndsWhenTheTorsoLeavesItsHeightRange) {
  Ant env;
  env.reset(0);
  Eigen::VectorXd qpos(15), qvel = Eigen::VectorXd::Zero(14);
  for (int i = 0; i < 15; ++i) qpos[i] = env.model()->qpos0[i];
  qpos[2] = 1.5;  // above 1.0
  env.set_state(qpos, qvel);
  EXPECT_TRUE(env.step(zero_action(env)).terminal);
}

TEST(Ant, ResetNoiseSeedsAndBadActions) {
  Ant a, b;
  expect_uniform_normal_reset_noise(a, 0.1, 0.1);
  expect_seeded(a, b, 30);
  expect_rejects_bad_actions(a);
}

}  // namespace
}  // namespace tla
