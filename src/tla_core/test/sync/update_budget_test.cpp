#include "tla_core/sync/update_budget.h"

#include <gtest/gtest.h>

#include <limits>

#include "tla_core/common/error.h"

namespace tla {
namespace {

TEST(UpdateBudget, AtOneUpdatePerStepItIsSyncModesSchedule) {
  const UpdateBudget budget(1.0, 100);
  EXPECT_EQ(budget.allowed(0), 0u);
  EXPECT_EQ(budget.allowed(100), 0u);
  EXPECT_EQ(budget.allowed(101), 1u);
  EXPECT_EQ(budget.allowed(350), 250u);
  EXPECT_TRUE(budget.may_update(249, 350));
  EXPECT_FALSE(budget.may_update(250, 350));
}

TEST(UpdateBudget, TheRatioScalesTheUpdatesTheDataAllows) {
  const UpdateBudget half(0.5, 0);
  EXPECT_EQ(half.allowed(9), 4u);
  EXPECT_EQ(half.allowed(10), 5u);
  const UpdateBudget four(4.0, 10);
  EXPECT_EQ(four.allowed(20), 40u);
  EXPECT_DOUBLE_EQ(four.ratio(30, 20), 3.0);
  EXPECT_EQ(four.ratio(5, 10), 0.0);  // nothing counted before start_steps
}

TEST(UpdateBudget, ARatioThatIsNotAPositiveNumberIsRejectedByName) {
  for (const double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    try {
      UpdateBudget(bad, 0);
      FAIL() << bad;
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find("updates_per_step"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace tla
