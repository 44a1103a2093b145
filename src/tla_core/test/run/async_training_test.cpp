#include "tla_core/run/async_training.h"

#include <gtest/gtest.h>

#include <memory>

#include "tla_core/common/error.h"
#include "pendulum_records.h"
#include "training_parts.h"

namespace tla {
namespace {

// The learner on its thread, one update per step stored, no checkpoints.
TrainConfig async_config() {
  TrainConfig config = resolve_config("", {"env=Pendulum-v1", "steps=20", "eval_episodes=2", "hidden=8,8",
                                           "batch_size=4", "start_steps=10", "replay_capacity=100",
                                           "checkpoint_every=0"});
  config.sync = false;
  config.updates_per_step = 1.0;
  return config;
}

TEST(AsyncTraining, ResumesOnceAndOnlyBeforeTheFirstTransition) {
  {
    TrainingParts parts("tla_async_training_resume_once", async_config());
    AsyncTraining training(parts.context());
    EXPECT_FALSE(training.resume());  // no checkpoint: from the start
    EXPECT_THROW(training.resume(), InvalidInput);
  }
  TrainingParts parts("tla_async_training_resume_late", async_config());
  AsyncTraining training(parts.context());
  ASSERT_EQ(training.push(pendulum_record(0), 0), Input::kUsed);
  EXPECT_THROW(training.resume(), InvalidInput);
}

// A checkpoint it cannot go on from (of another config): named, and the training goes on from
// the start with its thread.
TEST(AsyncTraining, AResumeThatFailsLeavesItAsItWas) {
  TrainingParts parts("tla_async_training_failed_resume", async_config());
  {
    TrainConfig other = async_config();
    other.hidden = {16, 16};
    RunJournal journal(other, parts.dir);
    journal.write_checkpoint(5, 0.0, "", *make_learner(other), OpenEpisodes::kDropped);
  }
  AsyncTraining training(parts.context());
  EXPECT_THROW(training.resume(), InvalidInput);
  for (std::uint64_t t = 0; t < 20; ++t) ASSERT_EQ(training.push(pendulum_record(t), 0), Input::kUsed);
  EXPECT_TRUE(training.ended());
  EXPECT_EQ(training.stats().transitions, 20u);
}

TEST(AsyncTraining, TheLastTrainingStepStopsTheThreadAndItsWeightsGoOutOnce) {
  TrainingParts parts("tla_async_training_end", async_config());
  AsyncTraining training(parts.context());
  ASSERT_NE(training.weights_to_send(), nullptr);  // version 0, the learner's own
  for (std::uint64_t t = 0; t < 19; ++t) ASSERT_EQ(training.push(pendulum_record(t), 0), Input::kUsed);
  EXPECT_FALSE(training.ended());
  ASSERT_EQ(training.push(pendulum_record(19), 0), Input::kUsed);
  EXPECT_TRUE(training.ended());
  EXPECT_EQ(training.push(pendulum_record(20), 0), Input::kDuplicate);
  const std::shared_ptr<const LearnerSnapshot> last = training.weights_to_send();
  ASSERT_NE(last, nullptr);
  EXPECT_EQ(training.weights_to_send(), nullptr);
  EXPECT_EQ(last->version, training.stats().updates);
  EXPECT_EQ(training.version(), last->version);
  EXPECT_EQ(training.acting_weights(), last);
  EXPECT_EQ(training.learner_stats().transitions, 20u);
  EXPECT_EQ(last->slow.parameters(), parts.learner->slow_actor().parameters());
  EXPECT_TRUE(parts.errors.empty());
}

}  // namespace
}  // namespace tla
