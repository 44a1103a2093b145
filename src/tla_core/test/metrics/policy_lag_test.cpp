#include "tla_core/metrics/policy_lag.h"

#include <gtest/gtest.h>

namespace tla {
namespace {

TEST(PolicyLag, CountsEachLagInItsPowerOfTwoBin) {
  PolicyLag lag;
  lag.add(10, 10);  // 0
  lag.add(11, 10);  // 1
  lag.add(13, 10);  // 3
  lag.add(12, 10);  // 2
  lag.add(17, 10);  // 7
  lag.add(18, 10);  // 8
  EXPECT_EQ(lag.bins(), (std::vector<std::uint64_t>{1, 1, 2, 1, 1}));
  EXPECT_EQ(lag.count(), 6u);
  EXPECT_EQ(lag.max(), 8u);
  EXPECT_DOUBLE_EQ(lag.mean(), 21.0 / 6.0);
  EXPECT_EQ(lag.summary(), "mean 3.5, max 8 (0: 1, 1: 1, 2-3: 2, 4-7: 1, 8-15: 1)");
}

TEST(PolicyLag, ABehaviourVersionAheadOfTheLearnerCountsAsNoLag) {
  PolicyLag lag;
  lag.add(3, 5);
  EXPECT_EQ(lag.bins(), (std::vector<std::uint64_t>{1}));
  EXPECT_EQ(PolicyLag().summary(), "mean 0.0, max 0");
  EXPECT_EQ(PolicyLag::bin_label(4), "8-15");
}

}  // namespace
}  // namespace tla
