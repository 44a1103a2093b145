#include "tla_core/common/rng.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tla {

TEST(Rng, SameSeedAndNameGiveTheSameStream) {
  Rng a(7, "slow_policy");
  Rng b(7, "slow_policy");
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next_u64(), b.next_u64());
}

TEST(Rng, ComponentNamesSeparateStreams) {
  EXPECT_NE(derive_seed(7, "slow_policy"), derive_seed(7, "fast_policy"));
  EXPECT_NE(derive_seed(7, "slow_policy"), derive_seed(8, "slow_policy"));
}

TEST(Rng, DistributionsHaveTheirMoments) {
  Rng rng(3);
  const int n = 200000;
  double sum = 0, sq = 0, usum = 0;
  int ones = 0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    sum += x;
    sq += x * x;
    const double u = rng.uniform(-2.0, 2.0);
    ASSERT_GE(u, -2.0);
    ASSERT_LT(u, 2.0);
    usum += u;
    ones += static_cast<int>(rng.uniform_int(2));
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sq / n, 1.0, 0.01);
  EXPECT_NEAR(usum / n, 0.0, 0.01);
  EXPECT_NEAR(static_cast<double>(ones) / n, 0.5, 0.01);
}

}  // namespace tla
