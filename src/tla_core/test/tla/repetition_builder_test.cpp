#include "tla_core/tla/repetition_builder.h"

#include <gtest/gtest.h>

#include "tla_core/common/error.h"

namespace tla {
namespace {

StepRecord record(int step, bool window_start, double reward, bool terminal = false, bool truncated = false) {
  StepRecord r;
  r.step = step;
  r.window_start = window_start;
  r.state = Vector::Constant(1, static_cast<float>(step));  // s_t = t
  r.action = Vector::Constant(1, 0.25f);
  r.slow_action = r.action;
  r.reward = reward;
  r.next_state = Vector::Constant(1, static_cast<float>(step + 1));
  r.terminal = terminal;
  r.truncated = truncated;
  return r;
}

const LearningTransition* find(const std::vector<LearningTransition>& ts, float from, float to) {
  for (const auto& t : ts) {
    if (t.state[0] == from && t.next_state[0] == to) return &t;
  }
  return nullptr;
}

}  // namespace

// Worked by hand: one 3-step repetition with rewards 1, 2, 4 and discount 0.5, ended by the next
// window at step 3. Sub-segments [i, k): [0,1) 1; [0,2) 1 + 0.5·2 = 2; [0,3) 1 + 1 + 0.25·4 = 3;
// [1,2) 2; [1,3) 2 + 0.5·4 = 4; [2,3) 4. Choice = k - i - 1; none done.
TEST(RepetitionBuilder, OneThreeStepRepetitionGivesSixSubSegmentsWithNStepReturns) {
  RepetitionBuilder builder(0.5, 6);
  EXPECT_TRUE(builder.add(record(0, true, 1.0)).empty());
  EXPECT_TRUE(builder.add(record(1, false, 2.0)).empty());
  EXPECT_TRUE(builder.add(record(2, false, 4.0)).empty());
  const std::vector<LearningTransition> ts = builder.add(record(3, true, -9.0));
  ASSERT_EQ(ts.size(), 6u);
  const struct {
    float from, to, reward;
    int choice;
  } expected[] = {{0, 1, 1, 0}, {0, 2, 2, 1}, {0, 3, 3, 2}, {1, 2, 2, 0}, {1, 3, 4, 1}, {2, 3, 4, 0}};
  for (const auto& e : expected) {
    const LearningTransition* t = find(ts, e.from, e.to);
    ASSERT_NE(t, nullptr) << e.from << " -> " << e.to;
    EXPECT_FLOAT_EQ(t->reward, e.reward) << e.from << " -> " << e.to;
    EXPECT_EQ(t->choice, e.choice);
    EXPECT_FALSE(t->done);
    EXPECT_EQ(t->action[0], 0.25f);
  }
}

TEST(RepetitionBuilder, OnlySegmentsReachingATerminalStateAreDone) {
  RepetitionBuilder builder(1.0, 6);
  builder.add(record(0, true, 1.0));
  const std::vector<LearningTransition> ts = builder.add(record(1, false, 1.0, true));
  ASSERT_EQ(ts.size(), 3u);
  EXPECT_TRUE(find(ts, 0, 2)->done);
  EXPECT_TRUE(find(ts, 1, 2)->done);
  EXPECT_FALSE(find(ts, 0, 1)->done);
  EXPECT_FLOAT_EQ(find(ts, 0, 2)->reward, 2.0f);
}

TEST(RepetitionBuilder, ATimeLimitEndsTheRepetitionWithoutDone) {
  RepetitionBuilder builder(1.0, 6);
  builder.add(record(0, true, 1.0));
  const std::vector<LearningTransition> ts = builder.add(record(1, false, 1.0, false, true));
  ASSERT_EQ(ts.size(), 3u);
  for (const auto& t : ts) EXPECT_FALSE(t.done);
}

TEST(RepetitionBuilder, RejectsARepetitionLongerThanMaxRepeatAndAnEpisodeWithoutStart) {
  RepetitionBuilder builder(1.0, 2);
  EXPECT_THROW(builder.check(record(0, false, 0.0)), InvalidInput);
  builder.add(record(0, true, 0.0));
  builder.add(record(1, false, 0.0));
  EXPECT_THROW(builder.check(record(2, false, 0.0)), InvalidInput);
  EXPECT_NO_THROW(builder.check(record(2, true, 0.0)));
}

}  // namespace tla
