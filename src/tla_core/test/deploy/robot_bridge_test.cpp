#include "tla_core/deploy/robot_bridge.h"

#include <gtest/gtest.h>

#include <limits>

#include "tla_core/common/error.h"

namespace tla {
namespace {

Vector one(float value) { return Vector::Constant(1, value); }

RobotBridge bridge(bool enabled = true, CommandWatchdog::SafeCommand safe = CommandWatchdog::SafeCommand::kHoldLast) {
  return RobotBridge(CommandWatchdog(0.5, safe, one(-2), one(2)), enabled);
}

}  // namespace

TEST(RobotBridge, NumbersObservationsAsOneDeterministicEpisode) {
  RobotBridge b = bridge();
  for (int step = 0; step < 3; ++step) {
    const Observation obs = b.observe(one(0.1f * static_cast<float>(step)), 1.0 + 0.05 * step);
    EXPECT_EQ(obs.episode, 0u);
    EXPECT_EQ(obs.step, step);
    EXPECT_EQ(obs.mode, ActMode::kEval);
    EXPECT_TRUE(obs.act);
    EXPECT_EQ(obs.weights_version, 0u);
    EXPECT_EQ(obs.state, one(0.1f * static_cast<float>(step)));
  }
  b.new_episode();
  const Observation next = b.observe(one(0), 1.2);
  EXPECT_EQ(next.episode, 1u);
  EXPECT_EQ(next.step, 0);
}

TEST(RobotBridge, StartsANewEpisodeAfterMaxEpisodeStepsSoStepNumbersCannotOverflow) {
  RobotBridge b(CommandWatchdog(0.5, CommandWatchdog::SafeCommand::kHoldLast, one(-2), one(2)), true, 3);
  for (int step = 0; step < 3; ++step) EXPECT_EQ(b.observe(one(0), 1.0 + 0.01 * step).step, step);
  EXPECT_TRUE(b.on_action(0, 2, one(1), false, 1.025));
  const Observation next = b.observe(one(0), 1.03);
  EXPECT_EQ(next.episode, 1u);
  EXPECT_EQ(next.step, 0);
  EXPECT_FALSE(b.on_action(0, 2, one(1), false, 1.031));  // the old episode's step is late now
  EXPECT_TRUE(b.on_action(1, 0, one(1), false, 1.032));
  EXPECT_EQ(b.observe(one(0), 1.04).step, 1);
}

TEST(RobotBridge, RefusesAMaxEpisodeStepsBelowOne) {
  EXPECT_THROW(RobotBridge(CommandWatchdog(0.5, CommandWatchdog::SafeCommand::kHoldLast, one(-2), one(2)), true, 0),
               InvalidInput);
}

TEST(RobotBridge, SendsTheNewestStepsActionClippedOnceAndDropsLateOnes) {
  RobotBridge b = bridge();
  b.observe(one(0), 1.0);
  b.observe(one(0), 1.05);  // step 1: the robot moved on before step 0's action came
  EXPECT_FALSE(b.on_action(0, 0, one(1), false, 1.06));
  EXPECT_EQ(b.late_actions(), 1u);
  const auto command = b.on_action(0, 1, one(5), true, 1.052);
  ASSERT_TRUE(command);
  EXPECT_EQ(*command, one(2));
  EXPECT_FALSE(b.on_action(0, 1, one(5), true, 1.053));  // answered already
  EXPECT_EQ(b.late_actions(), 1u);
  EXPECT_EQ(b.commands(), 1u);
  ASSERT_EQ(b.fast_latency().size(), 1u);
  EXPECT_NEAR(b.fast_latency().percentile(0.5), 0.002, 1e-9);
  EXPECT_EQ(b.slow_latency().size(), 0u);
}

TEST(RobotBridge, RefusesANonFiniteOrWrongSizeActionKeepingTheStepOpen) {
  RobotBridge b = bridge();
  b.observe(one(0), 1.0);
  EXPECT_THROW(b.on_action(0, 0, one(std::numeric_limits<float>::quiet_NaN()), false, 1.01), InvalidInput);
  EXPECT_THROW(b.on_action(0, 0, Vector::Zero(2), false, 1.01), InvalidInput);
  EXPECT_TRUE(b.on_action(0, 0, one(0.5f), false, 1.02));
}

TEST(RobotBridge, DisabledItSendsTheSafeCommandOnceThenNothingUntilEnabled) {
  RobotBridge b = bridge(true, CommandWatchdog::SafeCommand::kHoldLast);
  b.observe(one(0), 1.0);
  ASSERT_TRUE(b.on_action(0, 0, one(1.5f), false, 1.01));
  const auto stop = b.set_enabled(false);
  ASSERT_TRUE(stop);
  EXPECT_EQ(*stop, one(1.5f));  // hold: the last command
  EXPECT_FALSE(b.set_enabled(false));
  b.observe(one(0), 1.05);
  EXPECT_FALSE(b.on_action(0, 1, one(1), false, 1.06));
  EXPECT_FALSE(b.set_enabled(true));
  b.observe(one(0), 1.1);
  EXPECT_TRUE(b.on_action(0, 2, one(1), false, 1.11));
}

TEST(RobotBridge, AfterATimeoutObservationsStartANewEpisode) {
  RobotBridge b = bridge(true, CommandWatchdog::SafeCommand::kZeros);
  b.observe(one(0), 1.0);
  b.observe(one(0), 1.05);
  const CommandWatchdog::Check check = b.check(2.0);
  ASSERT_TRUE(check.safe);
  EXPECT_EQ(*check.safe, one(0));
  EXPECT_TRUE(b.timed_out());
  const Observation back = b.observe(one(0), 2.1);
  EXPECT_FALSE(b.timed_out());
  EXPECT_EQ(back.episode, 1u);
  EXPECT_EQ(back.step, 0);
}

}  // namespace tla
