#include "tla_core/tla/transition_builder.h"

#include <gtest/gtest.h>

namespace tla {
namespace {

Vector v(float x) { return Vector::Constant(1, x); }

StepRecord record(int step, float state, float slow, bool gate, float action, double reward, bool terminal = false,
                  bool truncated = false) {
  StepRecord r;
  r.episode = 0;
  r.step = step;
  r.state = v(state);
  r.slow_action = v(slow);
  r.gate = gate;
  if (gate) r.fast_action = v(action);
  r.action = v(action);
  r.reward = reward;
  r.next_state = v(state + 1);
  r.terminal = terminal;
  r.truncated = truncated;
  return r;
}

RewardConfig config() {
  RewardConfig c;
  c.slow_period = 3;
  c.energy_penalty = 1.0;
  c.consistency_penalty = 1.0;
  c.max_action = 2.0f;
  return c;
}

}  // namespace

// Worked by hand: tau = 3, p = j = 1, max_action = 2.
// Window A (steps 0-2): gate closed, slow action 0.5, rewards -1 -2 -3 -> slow reward -6, stored
// when window B starts (next state = state at step 3, not done).
// Window B (steps 3-4, cut short by the time limit): gate open, slow action 1, fast actions 0 and -1,
// rewards -4 -5. Energy -p*tau = -3 at the window start; consistency |0-1|/2 = 0.5 and |-1-1|/2 = 1,
// so fast rewards -4.5 and -6 and slow reward -3 - 4.5 - 6 = -13.5, stored at the truncation with
// not-done (bootstrap).
TEST(TransitionBuilder, ScriptedEpisodeWithPartialLastWindow) {
  TransitionBuilder builder(config());
  std::vector<BuiltTransitions> out;
  out.push_back(builder.add(record(0, 0, 0.5f, false, 0.5f, -1)));
  out.push_back(builder.add(record(1, 1, 0.5f, false, 0.5f, -2)));
  out.push_back(builder.add(record(2, 2, 0.5f, false, 0.5f, -3)));
  out.push_back(builder.add(record(3, 3, 1.0f, true, 0.0f, -4)));
  out.push_back(builder.add(record(4, 4, 1.0f, true, -1.0f, -5, false, true)));

  const std::vector<float> fast_rewards = {-1, -2, -3, -4.5f, -6};
  for (int i = 0; i < 5; ++i) {
    EXPECT_FLOAT_EQ(out[i].fast.reward, fast_rewards[i]) << i;
    EXPECT_FALSE(out[i].fast.done) << i;  // truncation is not done
    EXPECT_EQ(out[i].fast.action[0], i < 3 ? 0.5f : (i == 3 ? 0.0f : -1.0f));
  }
  EXPECT_TRUE(out[0].slow.empty());
  EXPECT_TRUE(out[1].slow.empty());
  EXPECT_TRUE(out[2].slow.empty());
  ASSERT_EQ(out[3].slow.size(), 1u);
  EXPECT_FLOAT_EQ(out[3].slow[0].reward, -6.0f);
  EXPECT_EQ(out[3].slow[0].state[0], 0.0f);
  EXPECT_EQ(out[3].slow[0].next_state[0], 3.0f);
  EXPECT_FALSE(out[3].slow[0].done);
  EXPECT_EQ(out[3].gate[0].choice, 0);
  ASSERT_EQ(out[4].slow.size(), 1u);
  EXPECT_FLOAT_EQ(out[4].slow[0].reward, -13.5f);
  EXPECT_FLOAT_EQ(out[4].gate[0].reward, -13.5f);
  EXPECT_EQ(out[4].gate[0].choice, 1);
  EXPECT_EQ(out[4].slow[0].action[0], 1.0f);
  EXPECT_EQ(out[4].slow[0].state[0], 3.0f);
  EXPECT_EQ(out[4].slow[0].next_state[0], 5.0f);
  EXPECT_FALSE(out[4].slow[0].done);
}

TEST(TransitionBuilder, TerminalStateIsDoneAndEnergyIsChargedInFull) {
  TransitionBuilder builder(config());
  builder.add(record(0, 0, 1.0f, true, 1.0f, 1.0));  // fast action equals the slow one: no consistency cost
  const BuiltTransitions last = builder.add(record(1, 1, 1.0f, true, 1.0f, 2.0, true));
  EXPECT_TRUE(last.fast.done);
  ASSERT_EQ(last.slow.size(), 1u);
  EXPECT_TRUE(last.slow[0].done);
  // -p * tau = -3 although the window lasted 2 steps, plus 1 + 2.
  EXPECT_FLOAT_EQ(last.slow[0].reward, 0.0f);
}

TEST(TransitionBuilder, WindowEndingWithTheEpisodeIsStoredOnce) {
  TransitionBuilder builder(config());
  std::size_t windows = 0;
  for (int t = 0; t < 6; ++t) windows += builder.add(record(t, t, 0.0f, false, 0.0f, -1, false, t == 5)).slow.size();
  EXPECT_EQ(windows, 2u);
  // A new episode starts clean.
  const BuiltTransitions first = builder.add(record(0, 0, 0.0f, false, 0.0f, -1));
  EXPECT_TRUE(first.slow.empty());
}

TEST(TransitionBuilder, ZeroSlowActionWhenFastRanForMultiDimensionalTasks) {
  RewardConfig c = config();
  c.zero_slow_action_when_fast = true;
  TransitionBuilder builder(c);
  builder.add(record(0, 0, 0.7f, true, 0.1f, 0));
  const BuiltTransitions out = builder.add(record(1, 1, 0.7f, true, 0.2f, 0, true));
  ASSERT_EQ(out.slow.size(), 1u);
  EXPECT_EQ(out.slow[0].action[0], 0.0f);
  EXPECT_EQ(out.gate[0].action[0], 0.7f);  // the gate keeps the slow action it saw
}

TEST(TransitionBuilder, ZeroSlowActionInTheGateStreamTooOnlyForWindowsTheFastPolicyRan) {
  RewardConfig c = config();
  c.zero_slow_action_when_fast = true;
  c.zero_slow_action_in_gate = true;
  TransitionBuilder builder(c);
  builder.add(record(0, 0, 0.7f, true, 0.1f, 0));
  builder.add(record(1, 1, 0.7f, true, 0.2f, 0));
  builder.add(record(2, 2, 0.7f, true, 0.3f, 0));
  const BuiltTransitions open = builder.add(record(3, 3, 0.4f, false, 0.4f, 0));  // starts a closed window
  ASSERT_EQ(open.gate.size(), 1u);
  EXPECT_EQ(open.slow[0].action[0], 0.0f);
  EXPECT_EQ(open.gate[0].action[0], 0.0f);
  EXPECT_EQ(open.gate[0].choice, 1);
  const BuiltTransitions closed = builder.add(record(4, 4, 0.4f, false, 0.4f, 0, true));
  ASSERT_EQ(closed.gate.size(), 1u);
  EXPECT_EQ(closed.slow[0].action[0], 0.4f);
  EXPECT_EQ(closed.gate[0].action[0], 0.4f);
  EXPECT_EQ(closed.gate[0].choice, 0);
}

}  // namespace tla
