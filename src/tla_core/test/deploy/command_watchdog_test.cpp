#include "tla_core/deploy/command_watchdog.h"

#include <gtest/gtest.h>

#include <limits>

#include "tla_core/common/error.h"

namespace tla {
namespace {

Vector vec(float a, float b) {
  Vector v(2);
  v << a, b;
  return v;
}

CommandWatchdog watchdog(CommandWatchdog::SafeCommand safe) { return CommandWatchdog(0.5, safe, vec(-1, -2), vec(1, 2)); }

}  // namespace

TEST(CommandWatchdog, ClipsEveryCommandToTheLimits) {
  CommandWatchdog dog = watchdog(CommandWatchdog::SafeCommand::kZeros);
  EXPECT_EQ(dog.clipped(vec(3, -5)), vec(1, -2));
  EXPECT_EQ(dog.clipped(vec(0.5f, 1.5f)), vec(0.5f, 1.5f));
  EXPECT_THROW(dog.clipped(Vector::Zero(3)), InvalidInput);
}

TEST(CommandWatchdog, SendsZerosAfterTheTimeoutAndSaysSoOnceThenResumes) {
  CommandWatchdog dog = watchdog(CommandWatchdog::SafeCommand::kZeros);
  EXPECT_FALSE(dog.observed(10.0));
  dog.clipped(vec(0.7f, 0.3f));
  EXPECT_FALSE(dog.check(10.4).safe);
  const CommandWatchdog::Check first = dog.check(10.6);
  ASSERT_TRUE(first.safe);
  EXPECT_EQ(*first.safe, vec(0, 0));
  EXPECT_TRUE(first.timed_out_now);
  const CommandWatchdog::Check second = dog.check(11.0);
  ASSERT_TRUE(second.safe);
  EXPECT_FALSE(second.timed_out_now);
  EXPECT_TRUE(dog.observed(11.1));  // observations are back
  EXPECT_FALSE(dog.timed_out());
  EXPECT_FALSE(dog.check(11.2).safe);
}

TEST(CommandWatchdog, HoldsTheLastClippedCommand) {
  CommandWatchdog dog = watchdog(CommandWatchdog::SafeCommand::kHoldLast);
  dog.observed(0.0);
  dog.clipped(vec(5, 1));
  const CommandWatchdog::Check late = dog.check(1.0);
  ASSERT_TRUE(late.safe);
  EXPECT_EQ(*late.safe, vec(1, 1));
}

TEST(CommandWatchdog, TimesOutAlsoWhenNoObservationEverCame) {
  CommandWatchdog dog = watchdog(CommandWatchdog::SafeCommand::kHoldLast);
  EXPECT_FALSE(dog.check(100.0).safe);
  const CommandWatchdog::Check late = dog.check(100.5);
  ASSERT_TRUE(late.safe);
  EXPECT_EQ(*late.safe, vec(0, 0));  // nothing to hold yet
}

TEST(CommandWatchdog, RefusesBadSettingsByName) {
  EXPECT_THROW(CommandWatchdog(0.0, CommandWatchdog::SafeCommand::kZeros, vec(-1, -1), vec(1, 1)), InvalidInput);
  EXPECT_THROW(CommandWatchdog(std::numeric_limits<double>::infinity(), CommandWatchdog::SafeCommand::kZeros,
                               vec(-1, -1), vec(1, 1)),
               InvalidInput);
  EXPECT_THROW(CommandWatchdog(0.5, CommandWatchdog::SafeCommand::kZeros, vec(1, -1), vec(-1, 1)), InvalidInput);
  try {
    CommandWatchdog::safe_command_from_string("brake");
    ADD_FAILURE() << "accepted";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()).rfind("safe_action: expected zeros or hold", 0), 0u) << e.what();
  }
  EXPECT_EQ(CommandWatchdog::safe_command_from_string("hold"), CommandWatchdog::SafeCommand::kHoldLast);
}

}  // namespace tla
