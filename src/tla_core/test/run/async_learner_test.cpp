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

// A learner restored from a checkpoint: its counts show before the thread's first round.
TEST(AsyncLearner, ProgressStartsFromTheLearnersCounts) {
  const auto learner = make_learner(small_config());
  for (std::uint64_t t = 0; t < 10; ++t) learner->observe(record(t));
  AsyncLearner async(*learner, UpdateBudget(1.0, 20));
  EXPECT_EQ(async.progress().transitions, 10u);
  EXPECT_EQ(async.finish().transitions, 10u);
}

TEST(AsyncLearner, AStepTheLearnerRejectsStopsTheThreadAndFinishSaysWhy) {
  const auto learner = make_learner(small_config());
  AsyncLearner async(*learner, UpdateBudget(1.0, 20));
  StepRecord wrong = record(0);
  wrong.state = Vector::Zero(4);
  async.push(wrong, 0);
  // A task for the stopped thread is refused, not left waiting.
  EXPECT_THROW(async.run_parked([](Learner&) {}), InvalidInput);
  EXPECT_TRUE(async.failed());
  EXPECT_THROW(async.finish(), InvalidInput);
}

// What a checkpoint needs: the learner, between two updates, with every step pushed stored.
TEST(AsyncLearner, ATaskRunParkedSeesEveryStepPushedBeforeItAndItsErrorComesBack) {
  const auto learner = make_learner(small_config());
  AsyncLearner async(*learner, UpdateBudget(1.0, 20));
  for (int round = 1; round <= 3; ++round) {
    for (std::uint64_t t = 0; t < 40; ++t) async.push(record(40 * (round - 1) + t), 0);
    std::uint64_t seen = 0;
    async.run_parked([&](Learner& parked) { seen = parked.stats().transitions; });
    EXPECT_EQ(seen, 40u * round);
  }
  EXPECT_THROW(async.run_parked([](Learner&) { throw InvalidInput("disk full"); }), InvalidInput);
  async.push(record(120), 0);  // the thread goes on
  EXPECT_EQ(async.finish().transitions, 121u);
  EXPECT_THROW(async.run_parked([](Learner&) {}), InvalidInput);  // stopped
}

// A learner that went on from a dead one's checkpoint publishes after the versions the policies hold.
TEST(AsyncLearner, VersionsGoOnAfterTheOnesThePoliciesHold) {
  const auto learner = make_learner(small_config());
  AsyncLearner async(*learner, UpdateBudget(1.0, 20));
  EXPECT_EQ(async.latest()->version, 0u);
  async.continue_versions_after(10);
  EXPECT_EQ(async.latest()->version, 11u);
  async.continue_versions_after(5);  // older than what goes out: nothing changes
  EXPECT_EQ(async.latest()->version, 11u);
  for (std::uint64_t t = 0; t < 60; ++t) async.push(record(t), 11);
  for (int i = 0; i < 2000 && async.latest()->version < 51; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(async.latest()->version, 51u);  // the 40 updates the budget allows, after 11
  EXPECT_EQ(async.finish().updates, 40u);
  EXPECT_EQ(async.version_offset(), 11u);
}

TEST(AsyncLearner, TheTabularAgentsHaveNoAsynchronousMode) {
  const TrainConfig config = resolve_config("", {"env=Gridworld-Straight", "algo=q", "steps=100"});
  const auto learner = make_learner(config);
  EXPECT_THROW(learner->store(StepRecord{}), InvalidInput);
  EXPECT_THROW(learner->update_once(), InvalidInput);
}

}  // namespace
}  // namespace tla
