#include "tla_core/envs/lunar_lander.h"

#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tla_core/common/error.h"

namespace tla {
namespace {

double shaping(const Vector& s) {
  return -100.0 * std::sqrt(s[0] * s[0] + s[1] * s[1]) - 100.0 * std::sqrt(s[2] * s[2] + s[3] * s[3]) -
         100.0 * std::abs(s[4]) + 10.0 * s[6] + 10.0 * s[7];
}

Vector act(float main, float lateral) {
  Vector a(2);
  a << main, lateral;
  return a;
}

StepResult run_until_end(LunarLander& env, const Vector& action, int* steps) {
  StepResult r;
  for (*steps = 0; *steps < 1000 && !r.terminal && !r.truncated; ++*steps) r = env.step(action);
  return r;
}

TEST(LunarLander, SpecsMatchThePublishedTask) {
  LunarLander env;
  EXPECT_EQ(env.observation_spec().size(), 8);
  EXPECT_EQ(env.action_spec().size(), 2);
  EXPECT_FLOAT_EQ(env.action_spec().low[1], -1.0f);
  EXPECT_DOUBLE_EQ(env.dt(), 0.02);
  EXPECT_EQ(env.max_episode_steps(), 1000);
}

TEST(LunarLander, TerrainHasTheFlatHelipadInTheMiddle) {
  LunarLander env;
  env.reset(3);
  const auto& y = env.terrain_heights();
  // The smoothing of three equal pad heights keeps 0.99 of them.
  for (int i = 4; i <= 6; ++i) EXPECT_NEAR(y[i], 0.99 * LunarLander::kHeight / 4.0, 1e-9);
  for (const double h : y) {
    EXPECT_GE(h, 0.0);
    EXPECT_LE(h, 0.99 * LunarLander::kHeight / 2.0);
  }
}

TEST(LunarLander, RewardIsTheShapingChangeMinusFuel) {
  LunarLander env;
  Vector s = env.reset(1);
  StepResult r = env.step(act(0.6f, -0.7f));  // main at (0.6 + 1) / 2 = 0.8, side at 0.7
  EXPECT_NEAR(r.reward, shaping(r.observation) - shaping(s) - 0.30 * 0.8 - 0.03 * 0.7, 1e-4);
  s = r.observation;
  r = env.step(act(-0.5f, 0.4f));  // both engines off: no fuel
  EXPECT_NEAR(r.reward, shaping(r.observation) - shaping(s), 1e-4);
}

TEST(LunarLander, TheMainEngineSlowsTheFall) {
  LunarLander off, on;
  off.reset(2);
  on.reset(2);
  StepResult a, b;
  for (int i = 0; i < 20; ++i) {
    a = off.step(act(0.0f, 0.0f));
    b = on.step(act(1.0f, 0.0f));
  }
  EXPECT_GT(b.observation[3], a.observation[3]);  // vertical speed: less negative with the engine
}

TEST(LunarLander, CrashingIsTerminalAtMinus100) {
  LunarLander env;
  env.reset(4);
  b2Body* lander = env.lander();
  lander->SetTransform(lander->GetPosition(), static_cast<float>(M_PI));  // upside down
  int steps = 0;
  const StepResult r = run_until_end(env, act(0.0f, 0.0f), &steps);
  EXPECT_TRUE(r.terminal);
  EXPECT_DOUBLE_EQ(r.reward, -100.0);
}

TEST(LunarLander, LeavingTheScreenIsTerminalAtMinus100) {
  LunarLander env;
  env.reset(4);
  env.lander()->SetLinearVelocity(b2Vec2(30.0f, 0.0f));
  int steps = 0;
  const StepResult r = run_until_end(env, act(0.0f, 0.0f), &steps);
  EXPECT_TRUE(r.terminal);
  EXPECT_GE(std::abs(r.observation[0]), 1.0f);
  EXPECT_DOUBLE_EQ(r.reward, -100.0);
}

// Box2D puts a body that has come to rest to sleep; a sleeping lander ends the episode at +100.
TEST(LunarLander, ALanderAtRestIsTerminalAtPlus100) {
  LunarLander env;
  env.reset(5);
  StepResult r = env.step(act(0.0f, 0.0f));
  EXPECT_FALSE(r.terminal);
  for (b2Body* body : {env.lander(), env.leg(0), env.leg(1)}) body->SetAwake(false);
  r = env.step(act(0.0f, 0.0f));
  EXPECT_TRUE(r.terminal);
  EXPECT_DOUBLE_EQ(r.reward, 100.0);
}

TEST(LunarLander, FallingWithTheEnginesOffEndsOnTheGround) {
  LunarLander env;
  env.reset(5);
  int steps = 0;
  const StepResult r = run_until_end(env, act(0.0f, 0.0f), &steps);
  EXPECT_TRUE(r.terminal);
  EXPECT_LT(steps, 200);
  EXPECT_TRUE(r.observation[6] == 1.0f || r.observation[7] == 1.0f || r.reward == -100.0);
}

TEST(LunarLander, SeededAndRejectsBadActions) {
  LunarLander a, b;
  EXPECT_EQ(a.reset(9), b.reset(9));
  for (int i = 0; i < 50; ++i) EXPECT_EQ(a.step(act(0.8f, 0.9f)).observation, b.step(act(0.8f, 0.9f)).observation);
  a.reset(9);
  b.reset(10);
  EXPECT_NE(a.terrain_heights(), b.terrain_heights());
  EXPECT_THROW(a.step(act(std::numeric_limits<float>::quiet_NaN(), 0.0f)), InvalidInput);
  EXPECT_THROW(a.step(Vector::Zero(3)), InvalidInput);
}

}  // namespace
// Gym checks "at rest, +100" after "crashed or off screen, -100": a step that both crashes and
// comes to rest ends with +100.
TEST(LunarLander, ComingToRestOverridesACrashAsInGym) {
  EXPECT_EQ(terminal_reward(true, 0.0, false), 100.0);
  EXPECT_EQ(terminal_reward(false, 1.5, false), 100.0);
  EXPECT_EQ(terminal_reward(true, 0.0, true), -100.0);
  EXPECT_EQ(terminal_reward(false, -1.0, true), -100.0);
  EXPECT_EQ(terminal_reward(false, 0.3, false), 100.0);
  EXPECT_FALSE(terminal_reward(false, 0.3, true));
}

}  // namespace tla
