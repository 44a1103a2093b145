#include "tla_core/metrics/episode_metrics.h"

#include <gtest/gtest.h>

namespace tla {
namespace {

ExecutedAction step(std::initializer_list<float> values, bool decision, bool fast, bool window, std::uint64_t macs) {
  ExecutedAction a;
  a.action = Vector(static_cast<Eigen::Index>(values.size()));
  int i = 0;
  for (const float x : values) a.action[i++] = x;
  a.decision = decision;
  a.fast = fast;
  a.window_start = window;
  a.macs = macs;
  return a;
}

}  // namespace

// Scripted 2-D actions: (1,0) (1,0) (1,2) (0,2).
// Repetition per step (share of dims equal to the previous step): -, 1, 0.5, 0.5 -> 2/4 = 50 %.
// Jerk per step (mean abs change over dims): -, 0, 1, 0.5 -> 1.5 / 4 = 0.375.
TEST(EpisodeMetrics, ScriptedActions) {
  EpisodeMetrics m;
  m.add_step(step({1, 0}, true, false, true, 110), -1.0);
  m.add_step(step({1, 0}, false, false, false, 0), -2.0);
  m.add_step(step({1, 2}, true, true, true, 111), -3.0);
  m.add_step(step({0, 2}, true, true, false, 1), 0.5);
  const EpisodeSummary s = m.summary();
  EXPECT_DOUBLE_EQ(s.episode_return, -5.5);
  EXPECT_EQ(s.length, 4);
  EXPECT_EQ(s.decisions, 3);
  EXPECT_EQ(s.fast_steps, 2);
  EXPECT_EQ(s.slow_steps, 2);
  EXPECT_EQ(s.macs, 222u);
  EXPECT_DOUBLE_EQ(s.action_repetition, 50.0);
  EXPECT_DOUBLE_EQ(s.jerk, 0.375);
  m.reset();
  EXPECT_EQ(m.summary().length, 0);
}

TEST(EpisodeMetrics, ConstantActionRepeatsEveryStepButTheFirst) {
  EpisodeMetrics m;
  for (int i = 0; i < 10; ++i) m.add_step(step({0.3f}, i == 0, false, i == 0, 0), 0);
  EXPECT_DOUBLE_EQ(m.summary().action_repetition, 90.0);
  EXPECT_DOUBLE_EQ(m.summary().jerk, 0.0);
}

}  // namespace tla
