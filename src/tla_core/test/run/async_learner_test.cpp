#include "tla_core/run/async_learner.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "tla_core/common/error.h"
#include "pendulum_records.h"
#include "tla_core/run/components.h"

namespace tla {
namespace {

TrainConfig small_config(const std::string& algo = "tla") {
  return resolve_config("", {"env=Pendulum-v1", "algo=" + algo, "steps=400", "hidden=8,8", "batch_size=8",
                             "start_steps=20", "replay_capacity=1000"});
}

StepRecord record(std::uint64_t total) { return pendulum_record(total); }

TEST(AsyncLearner, StoresEveryStepAndUpdatesNoFasterThanTheBudgetAllows) {
  const auto learner = make_learner(small_config());
  AsyncLearner async(*learner, UpdateBudget(2.0, 20));
  EXPECT_EQ(async.latest()->version, 0u);
  std::uint64_t acted_with = 0;
  for (std::uint64_t t = 0; t < 200; ++t) {
    async.push(record(t), acted_with);
    acted_with = async.latest()->version;
  }
  const AsyncStats stats = async.finish();
  EXPECT_EQ(stats.transitions, 200u);
  EXPECT_EQ(stats.dropped, 0u);
  EXPECT_LE(stats.updates, 2u * (200 - 20));
  EXPECT_LE(stats.update_to_data, 2.0);
  EXPECT_EQ(stats.lag.count(), 200u);
  EXPECT_EQ(learner->stats().updates, stats.updates);
  EXPECT_EQ(async.latest()->version, stats.updates);  // the last round was published
  EXPECT_EQ(async.latest()->gate.parameters(), learner->gate_network().parameters());
}

TEST(AsyncLearner, ProgressShowsTheThreadsCountsWhileItRuns) {
  const auto learner = make_learner(small_config());
  AsyncLearner async(*learner, UpdateBudget(1.0, 20));
  for (std::uint64_t t = 0; t < 60; ++t) async.push(record(t), 0);
  // The thread stores all 60 and then runs the 40 updates the budget allows.
  AsyncStats seen;
  for (int i = 0; i < 2000 && (seen.transitions < 60 || seen.updates < 40); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    seen = async.progress();
  }
  EXPECT_EQ(seen.transitions, 60u);
  EXPECT_EQ(seen.updates, 40u);
  EXPECT_DOUBLE_EQ(seen.update_to_data, 1.0);
  EXPECT_EQ(seen.lag.count(), 60u);
  EXPECT_EQ(async.finish().updates, 40u);
  EXPECT_EQ(async.latest()->stored.fast, learner->stored().fast);
  EXPECT_GT(async.latest()->stored.fast, 0u);
}

TEST(AsyncLearner, AStepTheLearnerRejectsStopsTheThreadAndFinishSaysWhy) {
  const auto learner = make_learner(small_config());
  AsyncLearner async(*learner, UpdateBudget(1.0, 20));
  StepRecord wrong = record(0);
  wrong.state = Vector::Zero(4);
  async.push(wrong, 0);
  while (!async.failed()) std::this_thread::yield();
  EXPECT_THROW(async.finish(), InvalidInput);
}

TEST(AsyncLearner, TheTabularAgentsHaveNoAsynchronousMode) {
  const TrainConfig config = resolve_config("", {"env=Gridworld-Straight", "algo=q", "steps=100"});
  const auto learner = make_learner(config);
  EXPECT_THROW(learner->store(StepRecord{}), InvalidInput);
  EXPECT_THROW(learner->update_once(), InvalidInput);
}

}  // namespace
}  // namespace tla
