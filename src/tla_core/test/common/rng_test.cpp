#include "tla_core/common/rng.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tla_core/common/error.h"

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

TEST(Rng, StateRoundTripsAndContinuesTheStream) {
  Rng a(11, "x");
  for (int i = 0; i < 5; ++i) a.next_u64();
  Rng b(0);
  b.set_state(a.state());
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a.next_u64(), b.next_u64());
  EXPECT_THROW(b.set_state("12 not a state"), InvalidInput);
}

TEST(EpisodeRng, EachEpisodeHasItsOwnStreamWhateverCameBefore) {
  EpisodeRng a(3, "slow_policy");
  EpisodeRng b(3, "slow_policy");
  a.of(0, false).next_u64();
  a.of(1, false).next_u64();
  const std::uint64_t a2 = a.of(2, false).next_u64();
  EXPECT_EQ(b.of(2, false).next_u64(), a2);  // b never saw episodes 0 and 1
  EXPECT_NE(EpisodeRng(3, "fast_policy").of(2, false).next_u64(), a2);
  EXPECT_NE(EpisodeRng(4, "slow_policy").of(2, false).next_u64(), a2);
}

TEST(EpisodeRng, AnEvaluationLeavesTheTrainingEpisodesStreamWhereItWas) {
  EpisodeRng interrupted(1, "switch");
  EpisodeRng straight(1, "switch");
  const std::uint64_t first = interrupted.of(5, false).next_u64();
  interrupted.of(6, true).next_u64();  // an evaluation episode in between
  EXPECT_EQ(straight.of(5, false).next_u64(), first);
  EXPECT_EQ(interrupted.of(5, false).next_u64(), straight.of(5, false).next_u64());
}

}  // namespace tla
