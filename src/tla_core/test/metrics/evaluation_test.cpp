#include "tla_core/metrics/evaluation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tla {
namespace {

EvaluationResult at(std::uint64_t steps, double mean_return) {
  EvaluationResult r;
  r.total_steps = steps;
  r.return_mean = mean_return;
  return r;
}

}  // namespace

// Worked by hand with the range [-200, 0]: returns -200, -100, 0 at steps 0, 100, 300 map to
// 0, 0.5, 1; trapezoids 100·(0 + 0.5)/2 + 200·(0.5 + 1)/2 = 25 + 150 = 175 over 300 steps.
TEST(NormalisedAuc, TrapezoidsOfTheNormalisedCurveOverItsSteps) {
  const ReturnRange range{-200.0, 0.0};
  EXPECT_DOUBLE_EQ(normalised_auc({at(0, -200), at(100, -100), at(300, 0)}, range), 175.0 / 300.0);
  EXPECT_DOUBLE_EQ(normalised_auc({at(0, -50)}, range), 0.75);
  EXPECT_DOUBLE_EQ(normalised_auc({at(0, -400), at(10, 50)}, range), 0.5);  // clamped to [0, 1]
  EXPECT_TRUE(std::isnan(normalised_auc({at(0, -50)}, ReturnRange{})));
  EXPECT_TRUE(std::isnan(normalised_auc({}, range)));
}

TEST(NormalisedAuc, TheCollectorKeepsTheRunningAucOfItsCurve) {
  EvaluationCollector collector(1, ReturnRange{-200.0, 0.0});
  EpisodeSummary e;
  e.evaluation = true;
  e.total_steps = 0;
  e.episode_return = -200.0;
  ASSERT_TRUE(collector.add(e));
  EXPECT_DOUBLE_EQ(collector.result().auc, 0.0);
  e.total_steps = 100;
  e.episode_return = 0.0;
  ASSERT_TRUE(collector.add(e));
  EXPECT_DOUBLE_EQ(collector.result().auc, 0.5);
  EXPECT_DOUBLE_EQ(collector.history().back().auc, 0.5);
}

// The asynchronous mode's learner may restart inside an evaluation and miss some of its
// episodes: the rest must not complete the next evaluation with that one's first episodes.
TEST(EvaluationCollector, AnEvaluationWithEpisodesMissingIsDroppedNotMixedIntoTheNext) {
  EvaluationCollector collector(3);
  EpisodeSummary e;
  e.evaluation = true;
  e.total_steps = 500;
  e.episode_return = -1000.0;
  EXPECT_FALSE(collector.add(e));  // one of three: the other two were lost
  e.total_steps = 1000;
  e.episode_return = -100.0;
  EXPECT_FALSE(collector.add(e));
  EXPECT_FALSE(collector.add(e));
  ASSERT_TRUE(collector.add(e));
  EXPECT_EQ(collector.result().total_steps, 1000u);
  EXPECT_DOUBLE_EQ(collector.result().return_mean, -100.0);
  EXPECT_EQ(collector.history().size(), 1u);
}

}  // namespace tla
