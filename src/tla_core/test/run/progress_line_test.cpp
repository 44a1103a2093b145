#include "tla_core/run/progress_line.h"

#include <gtest/gtest.h>

namespace tla {
namespace {

LearnerStats at(std::uint64_t transitions) {
  LearnerStats stats;
  stats.transitions = transitions;
  return stats;
}

TEST(ProgressLine, PrintsOnlyEveryReportPeriod) {
  ProgressLine progress(0, 100000, at(0), 10.0, 60.0);
  EXPECT_FALSE(progress.update(5.0, 500, at(500), std::nullopt));
  const auto line = progress.update(10.0, 1000, at(1000), std::nullopt);
  ASSERT_TRUE(line);
  EXPECT_NE(line->find("step 1000/100000  100.0 steps/s  last eval -  ETA 990 s"), std::string::npos) << *line;
  EXPECT_FALSE(progress.update(15.0, 1500, at(1500), -12.5));
  const auto next = progress.update(20.0, 2000, at(2000), -12.5);
  ASSERT_TRUE(next);
  EXPECT_NE(next->find("last eval -12.50"), std::string::npos) << *next;
}

// The random start steps run far faster than the learning ones: after a minute of learning the
// ETA follows the learning rate alone (a Hopper run once printed 214 s where 600 s remained).
TEST(ProgressLine, TheEtaFollowsTheRecentRateNotTheAverage) {
  ProgressLine progress(0, 120000, at(0), 10.0, 60.0);
  std::uint64_t step = 0;
  double wall = 0.0;
  for (int i = 0; i < 2; ++i) {  // 20 s of start steps at 2,000 steps/s
    wall += 10.0;
    step += 20000;
    progress.update(wall, step, at(step), std::nullopt);
  }
  std::optional<std::string> line;
  for (int i = 0; i < 12; ++i) {  // then two minutes of learning at 100 steps/s
    wall += 10.0;
    step += 1000;
    line = progress.update(wall, step, at(step), std::nullopt);
  }
  ASSERT_TRUE(line);
  EXPECT_DOUBLE_EQ(progress.recent_rate(), 100.0);
  EXPECT_NE(line->find("ETA 680 s"), std::string::npos) << *line;  // (120,000 - 52,000) / 100
}

TEST(ProgressLine, AResumedRunCountsOnlyItsOwnSteps) {
  ProgressLine progress(50000, 100000, at(50000), 10.0, 60.0);
  const auto line = progress.update(10.0, 51000, at(51000), std::nullopt);
  ASSERT_TRUE(line);
  EXPECT_DOUBLE_EQ(progress.recent_rate(), 100.0);
  EXPECT_NE(line->find("ETA 490 s"), std::string::npos) << *line;
}

}  // namespace
}  // namespace tla
