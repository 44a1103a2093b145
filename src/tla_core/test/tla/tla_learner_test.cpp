#include "tla_core/tla/tla_learner.h"

#include <gtest/gtest.h>

#include <limits>

#include "tla_core/common/archive.h"
#include "tla_core/common/error.h"

namespace tla {
namespace {

LearnerConfig small_config() {
  LearnerConfig c;
  c.td3.hidden = {8, 8};
  c.gate.hidden = {8, 8};
  c.rewards.slow_period = 2;
  c.rewards.max_action = 2.0f;
  c.batch_size = 4;
  c.replay_capacity = 100;
  c.start_steps = 3;
  return c;
}

StepRecord record(std::uint64_t total, int step, std::uint64_t episode = 0) {
  StepRecord r;
  r.episode = episode;
  r.step = step;
  r.total_step = total;
  r.state = Vector::Constant(3, 0.1f * static_cast<float>(step));
  r.slow_action = Vector::Constant(1, 0.5f);
  r.action = r.slow_action;
  r.next_state = Vector::Constant(3, 0.1f * static_cast<float>(step + 1));
  r.reward = -1.0;
  return r;
}

}  // namespace

TEST(TlaLearner, UpdatesFromStartStepsOnAndVersionsCount) {
  TlaLearner learner(3, 1, 2.0f, small_config(), 0);
  const std::vector<float> before = learner.gate_network().parameters();
  for (int t = 0; t < 3; ++t) learner.observe(record(t, t));
  EXPECT_EQ(learner.version(), 0u);
  EXPECT_EQ(learner.gate_network().parameters(), before);
  EXPECT_EQ(learner.stats().update_seconds, 0.0);  // no update yet, no time in updates
  for (int t = 3; t < 8; ++t) learner.observe(record(t, t));
  EXPECT_EQ(learner.version(), 5u);
  EXPECT_GT(learner.stats().update_seconds, 0.0);
  EXPECT_EQ(learner.version(), expected_version(8, 3));
  EXPECT_NE(learner.gate_network().parameters(), before);
  EXPECT_EQ(learner.fast_buffer().size(), 8u);
  EXPECT_EQ(learner.slow_buffer().size(), 3u);  // windows [0,1] [2,3] [4,5] stored when the next starts
}

TEST(TlaLearner, ValidThroughCoversTheUpdatesThatLeaveANetworkAsItIs) {
  TlaLearner learner(3, 1, 2.0f, small_config(), 0);
  const auto parameters = [&] {
    return std::vector<std::vector<float>>{learner.slow_actor().parameters(), learner.fast_actor().parameters(),
                                           learner.gate_network().parameters()};
  };
  int kept[3] = {0, 0, 0};
  for (int t = 0; t < 20; ++t) {
    const ValidThrough promised = learner.valid_through();
    const std::uint64_t through[3] = {promised.slow, promised.fast, promised.gate};
    const auto before = parameters();
    learner.observe(record(t, t));
    const auto after = parameters();
    const ValidThrough next = learner.valid_through();
    for (const std::uint64_t v : {next.slow, next.fast, next.gate}) EXPECT_GE(v, learner.version());
    for (int net = 0; net < 3; ++net) {
      if (learner.version() > through[net]) continue;
      EXPECT_EQ(after[net], before[net]) << "network " << net << " changed at version " << learner.version()
                                         << ", promised unchanged through " << through[net];
      ++kept[net];
    }
  }
  // 17 updates (versions 1..17) and warm-up: the actors are promised every other update, the gate none.
  EXPECT_EQ(kept[0], 3 + 9);
  EXPECT_EQ(kept[1], 3 + 9);
  EXPECT_EQ(kept[2], 3);
}

TEST(TlaLearner, NetworksOfAgentsThatDoNotLearnStayValidForever) {
  LearnerConfig config = small_config();
  config.layers = {false, false, true};  // TD3 alone: the fast layer
  TlaLearner learner(3, 1, 2.0f, config, 0);
  for (int t = 0; t < 6; ++t) learner.observe(record(t, t));
  const ValidThrough through = learner.valid_through();
  EXPECT_EQ(through.slow, std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(through.gate, std::numeric_limits<std::uint64_t>::max());
  EXPECT_LE(through.fast, learner.version() + 1);
}

TEST(TlaLearner, RejectsMalformedRecordsAndKeepsWhatItLearned) {
  TlaLearner learner(3, 1, 2.0f, small_config(), 0);
  for (int t = 0; t < 5; ++t) learner.observe(record(t, t));
  const std::vector<float> weights = learner.slow_actor().parameters();
  const std::size_t stored = learner.fast_buffer().size();

  StepRecord wrong = record(5, 5);
  wrong.state = Vector::Zero(4);
  EXPECT_THROW(learner.observe(wrong), InvalidInput);
  StepRecord nan = record(5, 5);
  nan.reward = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(learner.observe(nan), InvalidInput);
  EXPECT_THROW(learner.observe(record(4, 5)), InvalidInput);  // stale total_step
  EXPECT_THROW(learner.observe(record(5, 9)), InvalidInput);  // skipped steps
  StepRecord gate_without_fast = record(5, 5);
  gate_without_fast.gate = true;
  EXPECT_THROW(learner.observe(gate_without_fast), InvalidInput);

  EXPECT_EQ(learner.slow_actor().parameters(), weights);
  EXPECT_EQ(learner.fast_buffer().size(), stored);
  learner.observe(record(5, 5));  // the stream continues
  EXPECT_EQ(learner.fast_buffer().size(), stored + 1);
  learner.observe(record(6, 0, 1));  // a new episode may start at step 0
}

// The asynchronous mode's halves make the same learner as observe, to the last bit.
TEST(TlaLearner, ObserveIsStoreThenOneUpdateFromStartStepsOn) {
  TlaLearner whole(3, 1, 2.0f, small_config(), 0);
  TlaLearner halves(3, 1, 2.0f, small_config(), 0);
  for (int t = 0; t < 10; ++t) {
    whole.observe(record(t, t));
    halves.store(record(t, t));
    if (t >= 3) halves.update_once();
  }
  EXPECT_EQ(halves.version(), whole.version());
  EXPECT_EQ(halves.stats().transitions, whole.stats().transitions);
  EXPECT_EQ(halves.slow_actor().parameters(), whole.slow_actor().parameters());
  EXPECT_EQ(halves.fast_actor().parameters(), whole.fast_actor().parameters());
  EXPECT_EQ(halves.gate_network().parameters(), whole.gate_network().parameters());
}

// Several actor groups feed one learner: each group's records keep their own order and windows,
// however they interleave; one group's order is still checked.
TEST(TlaLearner, InterleavedActorGroupsBuildTheWindowsEachAlone) {
  TlaLearner apart(3, 1, 2.0f, small_config(), 0);
  TlaLearner interleaved(3, 1, 2.0f, small_config(), 0);
  std::vector<StepRecord> first, second;
  for (int t = 0; t < 6; ++t) {
    first.push_back(record(t, t, 0));
    StepRecord r = record(t, t, 1);
    r.reward = -2.0;
    r.actor = 1;
    second.push_back(r);
  }
  for (const auto& r : first) apart.store(r);
  for (const auto& r : second) apart.store(r);
  for (int t = 0; t < 6; ++t) {
    interleaved.store(first[t]);
    interleaved.store(second[t]);
  }
  EXPECT_EQ(interleaved.stats().transitions, 12u);
  EXPECT_EQ(interleaved.slow_buffer().size(), apart.slow_buffer().size());
  EXPECT_EQ(interleaved.gate_buffer().size(), apart.gate_buffer().size());
  EXPECT_EQ(interleaved.fast_buffer().size(), 12u);
  EXPECT_GT(interleaved.slow_buffer().size(), 0u);
  // A group's record out of its order is still rejected.
  StepRecord skipped = record(8, 8, 1);
  skipped.actor = 1;
  EXPECT_THROW(interleaved.store(skipped), InvalidInput);
  StepRecord new_group = record(9, 3, 7);
  new_group.actor = 2;
  EXPECT_THROW(interleaved.store(new_group), InvalidInput);
  // A learner of several groups takes a checkpoint only with the episodes in progress dropped.
  ArchiveWriter refused;
  EXPECT_THROW(interleaved.save(refused, OpenEpisodes::kRefused), InvalidInput);
}

// The asynchronous mode's checkpoint, taken inside the episodes of two groups: restored, the
// learner has what was stored and updated, and takes each group up at its next episode's start.
TEST(TlaLearner, ACheckpointWithTheOpenEpisodesDroppedTakesEachGroupUpAtItsNextEpisode) {
  TlaLearner original(3, 1, 2.0f, small_config(), 0);
  for (int t = 0; t < 5; ++t) {
    original.observe(record(2 * t, t, 0));
    StepRecord other = record(2 * t + 1, t, 1);
    other.actor = 1;
    original.store(other);
  }
  ArchiveWriter inside;
  EXPECT_THROW(original.save(inside, OpenEpisodes::kRefused), InvalidInput);
  ArchiveWriter out;
  original.save(out, OpenEpisodes::kDropped);
  const std::string bytes = out.release();
  TlaLearner restored(3, 1, 2.0f, small_config(), 0);
  ArchiveReader in(bytes, "checkpoint");
  restored.restore(in);
  EXPECT_EQ(restored.stats().transitions, original.stats().transitions);
  EXPECT_EQ(restored.version(), original.version());
  EXPECT_GT(restored.version(), 0u);
  EXPECT_EQ(restored.gate_network().parameters(), original.gate_network().parameters());
  EXPECT_EQ(restored.fast_buffer().size(), 0u);  // the transitions are the checkpoint store's
  // Group 0 is taken up at its next episode's start, not where it was.
  EXPECT_THROW(restored.store(record(10, 5, 0)), InvalidInput);
  StepRecord group_one = record(11, 5, 1);
  group_one.actor = 1;
  EXPECT_THROW(restored.store(group_one), InvalidInput);
  restored.store(record(12, 0, 2));
  group_one = record(13, 0, 3);
  group_one.actor = 1;
  restored.store(group_one);
  EXPECT_EQ(restored.stats().transitions, original.stats().transitions + 2);
}

TEST(TlaLearner, RejectsABadBatchSize) {
  LearnerConfig c = small_config();
  c.batch_size = -1;
  EXPECT_THROW(TlaLearner(3, 1, 2.0f, c, 0), InvalidInput);
}

TEST(FormatStepTime, SplitsTheStepIntoUpdatesAndTheRest) {
  const auto stats = [](std::uint64_t transitions, std::uint64_t updates, double update_seconds) {
    LearnerStats s;
    s.transitions = transitions;
    s.updates = updates;
    s.update_seconds = update_seconds;
    return s;
  };
  // 1,000 steps in 21.25 s, 800 of them with an update, 16 s in the updates.
  EXPECT_EQ(format_step_time(stats(1000, 800, 16.0), 21.25),
            "21.25 ms per step: updates 20.00 ms each, the rest 5.25 ms per step");
  // The same span, counted from a later start.
  EXPECT_EQ(format_step_time(stats(1500, 1200, 24.0), 21.25, stats(500, 400, 8.0)),
            "21.25 ms per step: updates 20.00 ms each, the rest 5.25 ms per step");
  EXPECT_EQ(format_step_time(stats(500, 0, 0.0), 1.0), "2.00 ms per step");  // before start_steps
  EXPECT_EQ(format_step_time(stats(0, 0, 0.0), 0.0), "0.00 ms per step");
}

}  // namespace tla
