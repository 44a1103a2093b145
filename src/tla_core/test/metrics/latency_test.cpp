#include "tla_core/metrics/latency.h"

#include <gtest/gtest.h>

#include "tla_core/common/error.h"

namespace tla {

TEST(LatencySamples, NearestRankPercentiles) {
  LatencySamples samples;
  EXPECT_EQ(samples.percentile(0.5), 0.0);
  for (int i = 100; i >= 1; --i) samples.add(i * 1e-3);  // 1..100 ms, in reverse
  EXPECT_DOUBLE_EQ(samples.percentile(0.5), 50e-3);
  EXPECT_DOUBLE_EQ(samples.percentile(0.99), 99e-3);
  EXPECT_DOUBLE_EQ(samples.percentile(1.0), 100e-3);
  EXPECT_DOUBLE_EQ(samples.percentile(0.0), 1e-3);
}

TEST(LatencySamples, KeepsOnlyTheNewestCapacitySamples) {
  LatencySamples samples(3);
  for (const double s : {9.0, 9.0, 9.0, 1.0, 2.0, 3.0}) samples.add(s);
  EXPECT_EQ(samples.size(), 3u);
  EXPECT_EQ(samples.count(), 6u);
  EXPECT_DOUBLE_EQ(samples.percentile(1.0), 3.0);
  EXPECT_THROW(LatencySamples(0), InvalidInput);
}

}  // namespace tla
