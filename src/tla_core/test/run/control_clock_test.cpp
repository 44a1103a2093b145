#include "tla_core/run/control_clock.h"

#include <gtest/gtest.h>

#include <thread>

#include "tla_core/common/error.h"

namespace tla {
namespace {

TEST(ControlClock, ThePeriodIsOneOverTheRateTimesTheTimeScale) {
  EXPECT_DOUBLE_EQ(ControlClock(20.0, 1.0).period_seconds(), 0.05);
  EXPECT_NEAR(ControlClock(25.0, 10.0).period_seconds(), 0.004, 1e-12);
}

TEST(ControlClock, AStepReadyAfterItsTickMissesItsDeadline) {
  ControlClock clock(1000.0, 1.0);  // 1 ms
  EXPECT_TRUE(clock.wait_for_tick());  // the first tick starts the schedule
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_FALSE(clock.wait_for_tick());
  EXPECT_EQ(clock.missed(), 1u);
}

TEST(ControlClock, ARateOrScaleThatIsNotPositiveIsRejectedByName) {
  try {
    ControlClock(0.0, 1.0);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("control_rate"), std::string::npos);
  }
  try {
    ControlClock(20.0, -2.0);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("time_scale"), std::string::npos);
  }
}

}  // namespace
}  // namespace tla
