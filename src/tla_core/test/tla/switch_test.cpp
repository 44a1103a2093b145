#include "tla_core/tla/switch.h"

#include <gtest/gtest.h>

#include "tla_core/common/error.h"

namespace tla {
namespace {

Observation obs(int step, std::uint64_t episode = 0, ActMode mode = ActMode::kExplore) {
  Observation o;
  o.episode = episode;
  o.step = step;
  o.state = Vector::Constant(1, static_cast<float>(step));
  o.mode = mode;
  return o;
}

const MacCosts kCosts{110, 1};  // window start: slow actor 100 + gate 10; fast step: 1

// Runs an episode of `length` steps where the gate opens in the windows listed.
ExecutedAction run_step(TlaSwitch& sw, const Observation& o, bool open_window) {
  if (is_window_start(o.step, sw.slow_period())) sw.begin_window(o, Vector::Constant(1, 0.5f), open_window);
  const Vector fast = Vector::Constant(1, -0.5f);
  return sw.execute(o, sw.fast_active(o) ? &fast : nullptr);
}

}  // namespace

TEST(TlaSwitch, GateNeverOpenOn200StepsWithTau6Makes34Decisions) {
  TlaSwitch sw(6, kCosts);
  int decisions = 0;
  std::uint64_t macs = 0;
  for (int t = 0; t < 200; ++t) {
    const ExecutedAction a = run_step(sw, obs(t), false);
    decisions += a.decision;
    macs += a.macs;
    EXPECT_EQ(a.action[0], 0.5f);
    EXPECT_FALSE(a.fast);
  }
  EXPECT_EQ(decisions, 34);  // ceil(200 / 6)
  EXPECT_EQ(macs, 34u * (100 + 10));
  EXPECT_EQ(sw.counts(obs(0)).slow_steps, 34);
}

TEST(TlaSwitch, OpenWindowsCountEveryFastStepAndNoExtraForTheSlowPass) {
  TlaSwitch sw(3, kCosts);
  int decisions = 0;
  std::uint64_t macs = 0;
  // 7 steps: windows [0,1,2] closed, [3,4,5] open, [6] closed.
  for (int t = 0; t < 7; ++t) {
    const ExecutedAction a = run_step(sw, obs(t), t >= 3 && t < 6);
    decisions += a.decision;
    macs += a.macs;
    EXPECT_EQ(a.fast, t >= 3 && t < 6);
    EXPECT_EQ(a.action[0], a.fast ? -0.5f : 0.5f);
  }
  EXPECT_EQ(decisions, 1 + 3 + 1);
  // 3 windows x (slow + gate) + 3 fast steps x fast actor.
  EXPECT_EQ(macs, 3u * 110 + 3u * 1);
  const EpisodeCounts c = sw.counts(obs(0));
  EXPECT_EQ(c.decisions, 5);
  EXPECT_EQ(c.fast_steps, 3);
  EXPECT_EQ(c.slow_steps, 3);
}

TEST(TlaSwitch, CompletesTheStepRecordFromThePostStepObservation) {
  TlaSwitch sw(2, kCosts);
  Observation o = obs(0);
  o.total_steps = 41;
  run_step(sw, o, true);
  Observation next = obs(1);
  next.reward = -2.5;
  next.truncated = true;
  const auto record = sw.complete(next);
  ASSERT_TRUE(record.has_value());
  EXPECT_EQ(record->total_step, 41u);
  EXPECT_EQ(record->step, 0);
  EXPECT_TRUE(record->gate);
  EXPECT_EQ(record->fast_action[0], -0.5f);
  EXPECT_EQ(record->slow_action[0], 0.5f);
  EXPECT_EQ(record->next_state[0], 1.0f);
  EXPECT_DOUBLE_EQ(record->reward, -2.5);
  EXPECT_TRUE(record->truncated);
  EXPECT_FALSE(sw.complete(next).has_value());  // only once
}

TEST(TlaSwitch, EvaluationLaneDoesNotDisturbAPausedTrainingWindow) {
  TlaSwitch sw(6, kCosts);
  run_step(sw, obs(0, 0), true);
  run_step(sw, obs(1, 0), true);
  // An evaluation episode runs with its own window and produces no learning records.
  for (int t = 0; t < 4; ++t) run_step(sw, obs(t, 5, ActMode::kEval), false);
  EXPECT_FALSE(sw.complete(obs(4, 5, ActMode::kEval)).has_value());
  // The training window resumes with its gate open and its counts.
  EXPECT_TRUE(sw.fast_active(obs(2, 0)));
  EXPECT_EQ(sw.counts(obs(2, 0)).fast_steps, 2);
}

TEST(TlaSwitch, ChosenLengthWindowsLastAsLongAsTheGateSaid) {
  // TempoRL: repetitions of 3, 1 and 2 steps over a 6-step episode.
  TlaSwitch sw(4, MacCosts{7, 0}, true);
  const int lengths[] = {3, 1, 2};
  int next = 0;
  int decisions = 0;
  std::uint64_t macs = 0;
  for (int t = 0; t < 6; ++t) {
    const Observation o = obs(t);
    if (sw.window_due(o)) {
      sw.begin_window(o, Vector::Constant(1, static_cast<float>(next)), false, lengths[next]);
      ++next;
    }
    const ExecutedAction a = sw.execute(o, nullptr);
    decisions += a.decision;
    macs += a.macs;
    EXPECT_EQ(a.repeat, a.window_start ? lengths[next - 1] : 0);
  }
  EXPECT_EQ(next, 3);
  EXPECT_EQ(decisions, 3);  // one per (action, repeat length) choice
  EXPECT_EQ(macs, 3u * 7);
  EXPECT_THROW(sw.begin_window(obs(6), Vector::Constant(1, 0.0f), false, 0), InvalidInput);
}

TEST(TlaSwitch, FixedWindowsRejectAnotherLength) {
  TlaSwitch sw(3, kCosts);
  EXPECT_THROW(sw.begin_window(obs(0), Vector::Constant(1, 0.0f), false, 2), InvalidInput);
  EXPECT_TRUE(sw.window_due(obs(3)));
  EXPECT_FALSE(sw.window_due(obs(4)));
}

TEST(TlaSwitch, RejectsAStepWithoutWindowAndAMissingFastAction) {
  TlaSwitch sw(3, kCosts);
  EXPECT_THROW(sw.execute(obs(1), nullptr), InvalidInput);
  sw.begin_window(obs(0), Vector::Constant(1, 0.0f), true);
  EXPECT_THROW(sw.execute(obs(0), nullptr), InvalidInput);
  EXPECT_THROW(TlaSwitch(0, kCosts), InvalidInput);
}

}  // namespace tla
