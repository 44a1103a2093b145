#include "tla_core/envs/decision_budget.h"

#include <gtest/gtest.h>

#include "tla_core/envs/env.h"

namespace tla {
namespace {

StepResult step_result(double reward) {
  StepResult r;
  r.reward = reward;
  return r;
}

TEST(DecisionBudget, UnboundedChargesNothing) {
  DecisionBudget budget;
  EXPECT_FALSE(budget.bounded());
  EXPECT_EQ(budget.left(), -1);
  StepResult r = step_result(-1.0);
  for (int i = 0; i < 100; ++i) budget.apply(true, r);
  EXPECT_FALSE(r.terminal);
  EXPECT_DOUBLE_EQ(r.reward, -1.0);
}

TEST(DecisionBudget, ChargesOnlyDecisionsAndEndsWithThePenaltyOnce) {
  DecisionBudget budget(3, -50.0);
  budget.reset();
  StepResult r = step_result(-1.0);
  budget.apply(true, r);   // 2 left
  budget.apply(false, r);  // a repeated action costs nothing
  budget.apply(true, r);   // 1 left
  EXPECT_EQ(budget.left(), 1);
  EXPECT_FALSE(r.terminal);
  StepResult last = step_result(-1.0);
  last.truncated = true;
  budget.apply(true, last);  // the last decision: the episode ends, penalised, terminal not truncated
  EXPECT_EQ(budget.left(), 0);
  EXPECT_TRUE(last.terminal);
  EXPECT_FALSE(last.truncated);
  EXPECT_DOUBLE_EQ(last.reward, -51.0);
  StepResult after = step_result(-1.0);
  budget.apply(true, after);  // nothing more is charged
  EXPECT_DOUBLE_EQ(after.reward, -1.0);
  budget.reset();
  EXPECT_EQ(budget.left(), 3);
}

TEST(DecisionBudget, ReachingTheGoalWithTheLastDecisionIsNotPenalised) {
  DecisionBudget budget(1, -50.0);
  budget.reset();
  StepResult goal = step_result(-1.0);
  goal.terminal = true;
  budget.apply(true, goal);
  EXPECT_TRUE(goal.terminal);
  EXPECT_DOUBLE_EQ(goal.reward, -1.0);
}

}  // namespace
}  // namespace tla
