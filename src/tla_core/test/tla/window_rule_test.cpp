#include "tla_core/tla/window_rule.h"

#include <gtest/gtest.h>

#include "tla_core/nn/mlp.h"

namespace tla {
namespace {

Observation obs(int step) {
  Observation o;
  o.step = step;
  o.state = Vector::Constant(1, static_cast<float>(step));
  o.mode = ActMode::kExplore;
  return o;
}

// A gate that always makes the same choice and counts how often it was asked.
class FixedChooser final : public GateChooser {
 public:
  explicit FixedChooser(int choice) : choice_(choice) {}
  GateChoice choose(const Mlp&, const Observation&, const Vector&) override {
    ++calls;
    GateChoice c;
    c.choice = choice_;
    c.open = choice_ == 1;
    return c;
  }
  int calls = 0;

 private:
  int choice_;
};

TEST(WindowRule, EachAlgorithmHoldsItsPolicysAction) {
  EXPECT_EQ(WindowRule(Algorithm::kTla).held_action(), HeldAction::kSlowPolicy);
  EXPECT_EQ(WindowRule(Algorithm::kTd3Ea).held_action(), HeldAction::kSlowPolicy);
  EXPECT_EQ(WindowRule(Algorithm::kTd3).held_action(), HeldAction::kZeros);
  EXPECT_EQ(WindowRule(Algorithm::kTempoRl).held_action(), HeldAction::kFastPolicy);
}

TEST(WindowRule, TlaAsksTheGateAndOpensTheFastLayerForTheWindow) {
  TlaSwitch sw(3, MacCosts{});
  FixedChooser open(1);
  const GateChoice choice = WindowRule(Algorithm::kTla).begin(sw, open, Mlp(), obs(0), Vector::Constant(1, 0.5f));
  EXPECT_EQ(open.calls, 1);
  EXPECT_TRUE(choice.open);
  EXPECT_TRUE(sw.fast_active(obs(0)));
  EXPECT_TRUE(sw.fast_active(obs(2)));
}

TEST(WindowRule, WithoutAGateTheChoiceIsFixedAndNoGateIsAsked) {
  FixedChooser never(0);
  TlaSwitch td3(1, MacCosts{});
  EXPECT_TRUE(WindowRule(Algorithm::kTd3).begin(td3, never, Mlp(), obs(0), Vector::Zero(1)).open);
  EXPECT_TRUE(td3.fast_active(obs(0)));
  TlaSwitch td3_ea(3, MacCosts{});
  EXPECT_FALSE(WindowRule(Algorithm::kTd3Ea).begin(td3_ea, never, Mlp(), obs(0), Vector::Zero(1)).open);
  EXPECT_FALSE(td3_ea.fast_active(obs(0)));
  EXPECT_EQ(never.calls, 0);
}

TEST(WindowRule, TempoRlHoldsTheActionForTheChosenLengthPlusOne) {
  TlaSwitch sw(6, MacCosts{}, true);
  FixedChooser two(2);  // output 2: three steps
  WindowRule(Algorithm::kTempoRl).begin(sw, two, Mlp(), obs(0), Vector::Constant(1, 0.25f));
  EXPECT_FALSE(sw.fast_active(obs(0)));
  for (int step = 0; step < 3; ++step) {
    EXPECT_FLOAT_EQ(sw.execute(obs(step), nullptr).action[0], 0.25f) << step;
  }
  EXPECT_TRUE(sw.window_due(obs(3)));
}

}  // namespace
}  // namespace tla
