#include "tla_core/metrics/decisions.h"

#include <gtest/gtest.h>

namespace tla {
namespace {

ExecutedAction step(bool window_start, bool fast, bool decision) {
  ExecutedAction a;
  a.window_start = window_start;
  a.fast = fast;
  a.decision = decision;
  return a;
}

// A TLA window of three steps kept slow (one decision), then one opened to the fast policy
// (three decisions, one slow step, three fast steps).
TEST(EpisodeCounts, CountsEachWindowKeptOnceAndEachFastStep) {
  EpisodeCounts counts;
  counts.add(step(true, false, true));
  counts.add(step(false, false, false));
  counts.add(step(false, false, false));
  counts.add(step(true, true, true));
  counts.add(step(false, true, true));
  counts.add(step(false, true, true));
  EXPECT_EQ(counts.decisions, 4);
  EXPECT_EQ(counts.slow_steps, 2);
  EXPECT_EQ(counts.fast_steps, 3);
}

}  // namespace
}  // namespace tla
