#include "tla_core/run/sync_training.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tla_core/common/error.h"
#include "pendulum_records.h"
#include "training_parts.h"

namespace tla {
namespace {

TrainConfig pendulum_config(int checkpoint_every) {
  return resolve_config("", {"env=Pendulum-v1", "steps=40", "eval_episodes=2", "hidden=8,8", "batch_size=4",
                             "start_steps=10", "replay_capacity=100",
                             "checkpoint_every=" + std::to_string(checkpoint_every)});
}

// The observation the graph waits at for training step total_steps, which acts with `version`.
Observation waiting_at(std::uint64_t total_steps, std::uint64_t version) {
  Observation obs;
  obs.state = Vector::Zero(3);
  obs.mode = ActMode::kExplore;
  obs.episode = total_steps / 5;
  obs.step = static_cast<int>(total_steps % 5);
  obs.total_steps = total_steps;
  obs.weights_version = version;
  return obs;
}

TEST(SyncTraining, AnObservationAheadOfTheLearnerGetsItsNetworksFromTheUpdateThatMakesThem) {
  TrainingParts parts("tla_sync_training_handshake", pendulum_config(0));
  SyncTraining training(parts.context());
  for (std::uint64_t t = 0; t < 10; ++t) ASSERT_EQ(training.add_transition(pendulum_record(t), 0), Input::kUsed);
  // Step 10 acts with version 0, which the learner has: sent now, nothing after.
  EXPECT_TRUE(training.wanted(waiting_at(10, 0)).slow);
  // Step 11 acts with version 1, which the 11th transition's update makes.
  EXPECT_FALSE(training.wanted(waiting_at(11, 1)).any());
  EXPECT_TRUE(parts.sent.empty());
  ASSERT_EQ(training.add_transition(pendulum_record(10), 7), Input::kUsed);
  ASSERT_EQ(parts.learner->version(), 1u);
  ASSERT_EQ(parts.sent.size(), 1u);
  EXPECT_TRUE(parts.sent[0].any());
  EXPECT_EQ(training.last_gate_version(), 7u);
}

TEST(SyncTraining, ACheckpointThatCannotBeWrittenIsNamedAndTheTransitionsItHeldAreLearned) {
  TrainingParts parts("tla_sync_training_failed_checkpoint", pendulum_config(5));
  SyncTraining training(parts.context([](std::uint64_t, const char*) { throw InvalidInput("disk full"); }));
  for (std::uint64_t t = 0; t < 8; ++t) ASSERT_EQ(training.add_transition(pendulum_record(t), 0), Input::kUsed);
  EXPECT_EQ(parts.learner->stats().transitions, 5u);  // 5-7 wait for the checkpoint at 5
  training.add_sim_part(5, 0, "sim bytes");
  ASSERT_EQ(parts.errors.size(), 1u);
  EXPECT_NE(parts.errors[0].find("could not write the checkpoint at 5 steps: disk full"), std::string::npos)
      << parts.errors[0];
  EXPECT_EQ(training.checkpoint_step(), 0u);
  EXPECT_EQ(parts.learner->stats().transitions, 8u);
  EXPECT_EQ(training.add_transition(pendulum_record(8), 0), Input::kUsed);
  EXPECT_EQ(training.add_transition(pendulum_record(2), 0), Input::kDuplicate);
}

}  // namespace
}  // namespace tla
