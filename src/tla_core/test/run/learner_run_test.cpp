#include "tla_core/run/learner_run.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <limits>
#include <thread>
#include <vector>

#include "tla_core/common/durable_file.h"
#include "tla_core/common/error.h"
#include "tla_core/nn/network_file.h"
#include "tla_core/run/components.h"
#include "tla_core/run/trainer.h"
#include "pendulum_records.h"

namespace tla {
namespace {

namespace fs = std::filesystem;

std::string temp_dir(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("tla_learner_run_" + name);
  fs::remove_all(dir);
  return dir.string();
}

TrainConfig small_config() {
  return resolve_config("", {"env=Pendulum-v1", "steps=20", "eval_episodes=2", "hidden=8,8", "batch_size=4",
                             "start_steps=10", "replay_capacity=100", "checkpoint_every=5"});
}

// The asynchronous mode's: the learner on its thread, one update per step stored.
TrainConfig async_config() {
  TrainConfig config = small_config();
  config.sync = false;
  config.updates_per_step = 1.0;
  return config;
}

StepRecord record(std::uint64_t total) { return pendulum_record(total); }

EpisodeSummary episode(std::uint64_t id, std::uint64_t at, bool evaluation, double ret = -100.0) {
  EpisodeSummary e;
  e.episode = id;
  e.evaluation = evaluation;
  e.total_steps = at;
  e.episode_return = ret;
  e.length = 5;
  e.truncated = true;
  return e;
}

// What a run told its node.
struct Told {
  std::vector<std::string> info, errors, waits;
  std::vector<NetworkUse> sent;
  int completed = 0;

  LearnerRun::Events events() {
    LearnerRun::Events e;
    e.info = [this](const std::string& line) { info.push_back(line); };
    e.warn = [](const std::string&) {};
    e.error = [this](const std::string& line) { errors.push_back(line); };
    e.send_weights = [this](const NetworkUse& wanted) { sent.push_back(wanted); };
    e.checkpoint_waits = [this](const std::string& what) { waits.push_back(what); };
    e.completed = [this] { ++completed; };
    return e;
  }
};

double clock_at_zero() { return 0.0; }

LearnerRun::Options options(const std::string& dir, std::uint32_t generation = 0) {
  LearnerRun::Options o;
  o.run_dir = dir;
  o.generation = generation;
  return o;
}

TEST(LearnerRun, HoldsTheTransitionsOfACheckpointUntilTheSimsPartIsInThenWritesIt) {
  const std::string dir = temp_dir("checkpoint");
  Told told;
  LearnerRun run(small_config(), options(dir), told.events(), clock_at_zero);
  for (std::uint64_t t = 0; t < 5; ++t) EXPECT_EQ(run.add_transition(record(t), 0), Input::kUsed);
  ASSERT_FALSE(told.waits.empty());
  EXPECT_EQ(told.waits.back(), "the sim's part of the checkpoint at 5 steps");
  // The next episode's transition waits: the checkpoint is the learner at 5 steps.
  EXPECT_EQ(run.add_transition(record(5), 0), Input::kUsed);
  EXPECT_EQ(run.learner().stats().transitions, 5u);
  EXPECT_EQ(run.add_transition(record(3), 0), Input::kDuplicate);
  EXPECT_EQ(run.add_episode(episode(0, 5, false)), Input::kUsed);
  EXPECT_EQ(run.add_episode(episode(0, 5, false)), Input::kDuplicate);
  run.add_sim_part(5, 1, "sim bytes");
  EXPECT_EQ(told.waits.back(), "");
  EXPECT_EQ(run.checkpoint_step(), 5u);
  EXPECT_EQ(run.learner().stats().transitions, 6u);  // the held one, learned after the write
  EXPECT_TRUE(fs::exists(dir + "/resume/step_5/state.bin"));

  // Started again (a restart of the node), the run goes on from there.
  Told again_told;
  LearnerRun again(small_config(), options(dir, 1), again_told.events(), clock_at_zero);
  const LearnerRun::SimResume point = again.resume();
  EXPECT_EQ(point.step, 5u);
  EXPECT_EQ(point.episodes, 1u);
  EXPECT_EQ(point.state, "sim bytes");
  EXPECT_EQ(again.checkpoint_step(), 5u);  // the status names the checkpoint it went on from
  EXPECT_EQ(again.learner().stats().transitions, 5u);
  EXPECT_EQ(again.add_episode(episode(0, 5, false)), Input::kDuplicate);  // recorded before the checkpoint
  EXPECT_EQ(again.add_transition(record(5), 0), Input::kUsed);
  fs::remove_all(dir);
}

TEST(LearnerRun, ARejectedTransitionIsCountedAndNamedAndTheRunGoesOn) {
  const std::string dir = temp_dir("rejected");
  Told told;
  LearnerRun run(small_config(), options(dir), told.events(), clock_at_zero);
  StepRecord wrong = record(0);
  wrong.state = Vector::Zero(4);
  EXPECT_EQ(run.add_transition(wrong, 0), Input::kRejected);
  EXPECT_EQ(run.learner().stats().rejected, 1u);
  ASSERT_EQ(told.errors.size(), 1u);
  EXPECT_NE(told.errors[0].find("rejected transition (episode 0 step 0 total_step 0)"), std::string::npos)
      << told.errors[0];
  EXPECT_EQ(run.add_transition(record(0), 0), Input::kUsed);
  EXPECT_EQ(run.learner().stats().transitions, 1u);
  fs::remove_all(dir);
}

TEST(LearnerRun, TheFinalEvaluationCompletesTheRunAndNothingIsRecordedAfter) {
  const std::string dir = temp_dir("final");
  Told told;
  double now = 0.0;
  LearnerRun run(small_config(), options(dir), told.events(), [&now] { return now; });
  run.progress();
  now = 11.0;
  const std::optional<std::string> line = run.progress();  // every 10 s
  ASSERT_TRUE(line);
  EXPECT_NE(line->find("0/20"), std::string::npos) << *line;
  run.add_episode(episode(0, 20, true, -100.0));
  EXPECT_EQ(told.completed, 0);
  run.add_episode(episode(1, 20, true, -200.0));
  EXPECT_EQ(told.completed, 1);
  EXPECT_TRUE(run.complete());
  EXPECT_TRUE(fs::exists(dir + "/final_evaluation.txt"));
  EXPECT_TRUE(fs::exists(dir + "/weights/slow.bin"));
  EXPECT_EQ(run.add_episode(episode(2, 20, true)), Input::kDuplicate);
  now = 30.0;
  EXPECT_FALSE(run.progress());
  EXPECT_EQ(told.completed, 1);
  fs::remove_all(dir);
}

TEST(LearnerRun, ARunFoundCompleteRecordsNothing) {
  const std::string dir = temp_dir("found_complete");
  Told told;
  LearnerRun::Options o = options(dir);
  o.complete = true;
  LearnerRun run(small_config(), o, told.events(), clock_at_zero);
  EXPECT_TRUE(run.complete());
  EXPECT_EQ(run.add_episode(episode(0, 20, true)), Input::kDuplicate);
  EXPECT_EQ(run.add_transition(record(0), 0), Input::kDuplicate);
  EXPECT_EQ(run.learner().stats().transitions, 0u);
  EXPECT_THROW(run.resume(), InvalidInput);  // it would rewrite the complete run's files
  fs::remove_all(dir);
}

TEST(LearnerRun, AnObservationSentAgainIsARepeatButTheOneAnEvaluationInterruptsIsNot) {
  const std::string dir = temp_dir("repeat");
  Told told;
  LearnerRun run(small_config(), options(dir), told.events(), clock_at_zero);
  Observation obs;
  obs.state = Vector::Zero(3);
  obs.step = 2;
  obs.act = false;
  EXPECT_FALSE(run.at_observation(obs).repeat);
  obs.act = true;
  EXPECT_FALSE(run.at_observation(obs).repeat);
  EXPECT_TRUE(run.at_observation(obs).repeat);
  fs::remove_all(dir);
}

TEST(LearnerRun, SavedWeightsAreEvaluatedCurrentForEveryVersionAndTheTableWritten) {
  const std::string trained = temp_dir("trained");
  {
    Told told;
    LearnerRun run(small_config(), options(trained), told.events(), clock_at_zero);
    run.add_episode(episode(0, 20, true));
    run.add_episode(episode(1, 20, true));
    ASSERT_TRUE(fs::exists(trained + "/weights/gate.bin"));
  }
  Told told;
  LearnerRun::Options o = options(trained);
  o.weights_dir = trained + "/weights";
  LearnerRun run(small_config(), o, told.events(), clock_at_zero);
  EXPECT_FALSE(run.learning());
  EXPECT_EQ(run.valid_through().gate, std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(run.add_transition(record(0), 0), Input::kDuplicate);
  EXPECT_THROW(run.resume(), InvalidInput);
  run.add_episode(episode(0, 0, true, -3.0));
  run.add_episode(episode(1, 0, true, -5.0));
  EXPECT_EQ(told.completed, 1);
  const std::string table = read_file(trained + "/evaluation.txt");
  EXPECT_NE(table.find("evaluation of " + o.weights_dir), std::string::npos) << table;
  EXPECT_NE(table.find("-4.00"), std::string::npos) << table;
  fs::remove_all(trained);
}

TEST(LearnerRun, ARunWithoutARunDirectoryIsRejected) {
  Told told;
  EXPECT_THROW(LearnerRun(small_config(), options(""), told.events(), clock_at_zero), InvalidInput);
}

// The asynchronous mode, two actor groups: each group's steps are pushed in its own order, one
// lost on the way drops the rest of its episode, the last training step ends the learner's
// thread, and the weights sent last are the ones the final evaluation records and the run saves.
TEST(LearnerRun, AsynchronousGroupsFeedTheThreadAndTheSentWeightsAreTheSaved) {
  const std::string dir = temp_dir("async");
  TrainConfig config = async_config();
  config.actor_groups = 2;
  Told told;
  LearnerRun run(config, options(dir), told.events(), clock_at_zero);
  ASSERT_TRUE(run.asynchronous());
  ASSERT_NE(run.weights_to_send(), nullptr);  // the first weights, version 0
  EXPECT_EQ(run.weights_to_send(), nullptr);  // and once only
  // Group g's step k: the run's step 2k + g, in 5-step episodes of its own.
  const auto group_record = [](std::uint32_t g, std::uint64_t k) {
    StepRecord r = record(k);
    r.actor = g;
    r.episode = 2 * (k / 5) + g;
    r.total_step = 2 * k + g;
    return r;
  };
  int dropped = 0;
  for (std::uint64_t k = 0; k < 10; ++k) {
    EXPECT_EQ(run.add_transition(group_record(0, k), 0), Input::kUsed);
    if (k == 1) continue;  // group 1's step 1 is lost: steps 2-4 of its episode are dropped
    const Input input = run.add_transition(group_record(1, k), 0);
    if (k >= 2 && k <= 4) {
      EXPECT_EQ(input, Input::kDropped) << k;
      ++dropped;
    } else {
      EXPECT_EQ(input, Input::kUsed) << k;
    }
  }
  EXPECT_EQ(dropped, 3);
  EXPECT_FALSE(run.training_ended());  // 16 of 20 steps are in
  ASSERT_TRUE(run.async_stats());
  EXPECT_EQ(run.async_stats()->dropped, 3u);
  // The final evaluation begins: the training ends, and its weights go out.
  EpisodeSummary final_episode = episode(100, 20, true);
  final_episode.deadline_misses = 4;
  EXPECT_EQ(run.add_episode(final_episode), Input::kUsed);
  EXPECT_TRUE(run.training_ended());
  const AsyncStats stats = *run.async_stats();
  EXPECT_EQ(stats.transitions, 16u);
  EXPECT_LE(stats.updates, 16u - 10u);
  EXPECT_EQ(stats.dropped, 3u);
  EXPECT_EQ(run.add_transition(group_record(0, 10), 0), Input::kDuplicate);  // after the training
  const std::shared_ptr<const LearnerSnapshot> last = run.weights_to_send();
  ASSERT_NE(last, nullptr);
  EXPECT_EQ(last->version, stats.updates);
  EXPECT_EQ(run.add_episode(episode(102, 20, true)), Input::kUsed);
  EXPECT_EQ(told.completed, 1);
  EXPECT_EQ(run.deadline_misses(), 4u);
  EXPECT_EQ(read_file(dir + "/weights/fast.bin"), read_file(dir + "/checkpoints/step_20/fast.bin"));
  // A checkpoint every 5 transitions pushed (the dropped ones are not).
  EXPECT_TRUE(told.errors.empty()) << told.errors.front();
  EXPECT_TRUE(fs::exists(dir + "/resume/step_15/state.bin"));
  EXPECT_TRUE(fs::exists(dir + "/resume/step_20/state.bin"));  // the training's end
  fs::remove_all(dir);
}

// Waits for the learner's thread to reach `updates`.
void wait_for_updates(const LearnerRun& run, std::uint64_t updates) {
  for (int i = 0; i < 4000 && run.async_stats()->updates < updates; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(run.async_stats()->updates, updates);
}

// A learner that dies in the asynchronous mode loses only what came after its last checkpoint:
// started again, it goes on from the learner and the records there, with the sims that kept
// running, each taken up at its next episode's start.
TEST(LearnerRun, AnAsynchronousLearnerStartedAgainGoesOnFromItsCheckpoint) {
  const std::string dir = temp_dir("async_resume");
  TrainConfig config = async_config();
  config.start_steps = 2;
  {
    Told told;
    LearnerRun run(config, options(dir), told.events(), clock_at_zero);
    for (std::uint64_t t = 0; t < 9; ++t) ASSERT_EQ(run.add_transition(record(t), 0), Input::kUsed);
    wait_for_updates(run, 7);  // all the budget allows before the 10th step
    EXPECT_EQ(run.add_episode(episode(0, 5, false)), Input::kUsed);
    ASSERT_EQ(run.add_transition(record(9), 0), Input::kUsed);
    EXPECT_EQ(run.checkpoint_step(), 10u);
    ASSERT_TRUE(fs::exists(dir + "/resume/step_10/state.bin"));
    EXPECT_EQ(run.add_episode(episode(1, 10, false)), Input::kUsed);  // after the checkpoint
    for (std::uint64_t t = 10; t < 12; ++t) ASSERT_EQ(run.add_transition(record(t), 0), Input::kUsed);
  }  // the learner dies here, its thread with it

  Told told;
  LearnerRun again(config, options(dir, 1), told.events(), clock_at_zero);
  const LearnerRun::SimResume point = again.resume();
  EXPECT_EQ(point.step, 10u);
  EXPECT_EQ(point.episodes, 1u);
  EXPECT_EQ(point.state, "");  // the sims go on where they are
  EXPECT_EQ(again.checkpoint_step(), 10u);
  EXPECT_EQ(again.stats().transitions, 10u);
  // 7 updates, or 8 if the thread took the 10th step and updated once before the checkpoint, or
  // since the restore (the budget allows 8): read from one snapshot, whose counts agree.
  const std::shared_ptr<const LearnerSnapshot> restored = again.weights_to_send();
  ASSERT_NE(restored, nullptr);
  EXPECT_EQ(restored->stats.transitions, 10u);
  EXPECT_TRUE(restored->stats.updates == 7u || restored->stats.updates == 8u) << restored->stats.updates;
  EXPECT_EQ(restored->version, restored->stats.updates);
  EXPECT_NE(restored->slow.parameters(), make_learner(config)->slow_actor().parameters());
  EXPECT_THROW(again.resume(), InvalidInput);  // once, before the first transition
  EXPECT_EQ(again.add_episode(episode(0, 5, false)), Input::kDuplicate);  // in the checkpoint
  EXPECT_EQ(again.add_episode(episode(1, 10, false)), Input::kUsed);      // lost with the learner
  // The sim is in episode 2 by now: taken up at episode 3's start. Its policies act with the
  // dead learner's version 50: this one's weights go out as 51 on.
  constexpr std::uint64_t held = 50;
  EXPECT_EQ(again.add_transition(record(13), held), Input::kDropped);
  const std::shared_ptr<const LearnerSnapshot> renumbered = again.weights_to_send();
  ASSERT_NE(renumbered, nullptr);
  EXPECT_GE(renumbered->version, held + 1);  // from the first transition, dropped or not
  for (std::uint64_t t = 15; t < 20; ++t) ASSERT_EQ(again.add_transition(record(t), held), Input::kUsed);
  // Steps acted with this learner's own newest version renumber nothing.
  for (std::uint64_t t = 20; t < 24; ++t) ASSERT_EQ(again.add_transition(record(t), again.version()), Input::kUsed);
  EXPECT_FALSE(again.training_ended());  // 19 of 20
  EXPECT_EQ(again.add_transition(record(24), held), Input::kUsed);
  EXPECT_TRUE(again.training_ended());
  EXPECT_EQ(again.async_stats()->transitions, 20u);
  EXPECT_EQ(again.async_stats()->dropped, 1u);  // step 13, not the checkpoint's 10 transitions
  const std::shared_ptr<const LearnerSnapshot> last = again.weights_to_send();
  ASSERT_NE(last, nullptr);
  EXPECT_EQ(again.version(), last->version);  // the status's, renumbered also after the training
  // The learner's updates renumbered from its version when the first transition came, 7 or 8.
  const std::uint64_t offset = last->version - again.async_stats()->updates;
  EXPECT_TRUE(offset == held + 1 - 7 || offset == held + 1 - 8) << offset;
  // The lag counts from the renumbered versions (the learner's own, 7 or 8, are behind 50: lag 0).
  EXPECT_GE(again.async_stats()->lag.max(), 1u);
  EXPECT_LE(again.async_stats()->lag.max(), last->version - held);
  EXPECT_TRUE(fs::exists(dir + "/resume/step_15/state.bin"));
  fs::remove_all(dir);
}

// A learner that dies after the training, in the final evaluation or before it: the sims have
// gone on, so the one started again runs the final evaluation itself, with the training's last
// weights, as tla_train --eval-only would, and completes the run.
TEST(LearnerRun, AnAsynchronousLearnerStartedAfterTheTrainingRunsTheFinalEvaluationItself) {
  const std::string dir = temp_dir("async_after_training");
  const TrainConfig config = async_config();
  std::shared_ptr<const LearnerSnapshot> last;
  {
    Told told;
    LearnerRun run(config, options(dir), told.events(), clock_at_zero);
    EXPECT_EQ(run.add_episode(episode(0, 5, false)), Input::kUsed);
    for (std::uint64_t t = 0; t < 20; ++t) ASSERT_EQ(run.add_transition(record(t), 0), Input::kUsed);
    ASSERT_TRUE(run.training_ended());
    last = run.weights_to_send();
    ASSERT_NE(last, nullptr);
    // The end's checkpoint once its weights are out: the sims' final evaluation does not wait.
    EXPECT_FALSE(fs::exists(dir + "/resume/step_20"));
    run.weights_sent();
    EXPECT_TRUE(fs::exists(dir + "/resume/step_20/state.bin"));
    EXPECT_EQ(run.checkpoint_step(), 20u);
    EXPECT_EQ(run.add_episode(episode(7, 20, true, -50.0)), Input::kUsed);  // then it dies
    EXPECT_EQ(told.completed, 0);
  }
  ASSERT_TRUE(fs::exists(dir + "/resume/step_20/state.bin"));
  Told told;
  LearnerRun again(config, options(dir, 1), told.events(), clock_at_zero);
  EXPECT_EQ(again.resume().step, 20u);
  EXPECT_TRUE(again.training_ended());
  EXPECT_EQ(again.async_stats()->transitions, 20u);
  EXPECT_EQ(told.completed, 1);
  EXPECT_TRUE(again.complete());
  EXPECT_EQ(load_network(dir + "/weights/slow.bin").parameters(), last->slow.parameters());
  // Its evaluation is the in-process one of those weights, recorded once at the run's end.
  double expected = 0.0;
  const std::vector<EpisodeSummary> episodes = evaluate_networks(config, last->slow, last->fast, last->gate);
  ASSERT_EQ(episodes.size(), 2u);
  for (const EpisodeSummary& e : episodes) expected += e.episode_return / 2.0;
  const std::string progress = read_file(dir + "/progress.csv");
  const std::string final_row = progress.substr(progress.rfind('\n', progress.size() - 2) + 1);
  EXPECT_EQ(final_row.substr(0, final_row.find(',')), "20") << progress;
  EXPECT_NEAR(std::stod(final_row.substr(final_row.find(',') + 1)), expected, 1e-5) << progress;
  EXPECT_EQ(progress.find("\n20,"), progress.rfind("\n20,")) << progress;  // once
  EXPECT_NE(expected, -50.0);
  // What the sims still send of theirs is not recorded.
  EXPECT_EQ(again.add_episode(episode(9, 20, true)), Input::kDuplicate);
  fs::remove_all(dir);
}

// A checkpoint that cannot be written is named, and the run goes on from where it was.
TEST(LearnerRun, AnAsynchronousCheckpointThatFailsIsNamedAndTheRunGoesOn) {
  const std::string dir = temp_dir("async_failed_checkpoint");
  const TrainConfig config = async_config();
  LearnerRun::Options o = options(dir);
  o.crash_hook = [](std::uint64_t step, const char*) {
    if (step == 5) throw InvalidInput("disk full");
  };
  Told told;
  LearnerRun run(config, o, told.events(), clock_at_zero);
  for (std::uint64_t t = 0; t < 12; ++t) ASSERT_EQ(run.add_transition(record(t), 0), Input::kUsed);
  ASSERT_EQ(told.errors.size(), 1u);
  EXPECT_NE(told.errors.front().find("could not write the checkpoint at 5 steps: disk full"), std::string::npos)
      << told.errors.front();
  EXPECT_EQ(run.checkpoint_step(), 10u);
  for (std::uint64_t t = 12; t < 20; ++t) ASSERT_EQ(run.add_transition(record(t), 0), Input::kUsed);
  EXPECT_TRUE(run.training_ended());
  EXPECT_EQ(run.async_stats()->transitions, 20u);
  fs::remove_all(dir);
}

TEST(LearnerRun, AnAsynchronousTransitionWithBadValuesIsRejectedAndTheThreadGoesOn) {
  const std::string dir = temp_dir("async_bad");
  const TrainConfig config = async_config();
  Told told;
  LearnerRun run(config, options(dir), told.events(), clock_at_zero);
  StepRecord bad = record(0);
  bad.state = Vector::Zero(7);
  EXPECT_EQ(run.add_transition(bad, 0), Input::kRejected);
  ASSERT_FALSE(told.errors.empty());
  EXPECT_NE(told.errors.back().find("state"), std::string::npos) << told.errors.back();
  for (std::uint64_t t = 0; t < 20; ++t) EXPECT_EQ(run.add_transition(record(t), 0), Input::kUsed);
  EXPECT_TRUE(run.training_ended());
  EXPECT_EQ(run.async_stats()->transitions, 20u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tla
