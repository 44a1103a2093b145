#include "tla_core/envs/gridworld.h"

#include <gtest/gtest.h>

#include <limits>

#include "tla_core/common/error.h"
#include "tla_core/envs/registry.h"

namespace tla {
namespace {

Vector move(int m) { return Vector::Constant(1, static_cast<float>(m)); }

TEST(Gridworld, OptimalPathLengthsMatchThePaper) {
  EXPECT_EQ(Gridworld(straight_layout()).shortest_path(), 30);
  EXPECT_EQ(Gridworld(slalom_layout()).shortest_path(), 15);
  EXPECT_EQ(slalom_layout().decision_budget, 15);
  EXPECT_EQ(Gridworld(combined_layout()).shortest_path(), 33 + 2 + 3 + 2 + 35);
  EXPECT_EQ(combined_layout().decision_budget, 60);
  EXPECT_EQ(straight_layout().budget_penalty, -50.0);
  EXPECT_EQ(slalom_layout().budget_penalty, -50.0);
  EXPECT_EQ(combined_layout().budget_penalty, -100.0);
}

// The facts the paper's results rest on: one step per decision cannot finish Straight within 15
// decisions; repeating every action 4 times finishes Straight optimally, but never reaches the
// goal of Slalom or Combined (their overshooting turn).
TEST(Gridworld, LayoutsSeparateTheAgentsAsThePaperDescribes) {
  EXPECT_GT(Gridworld(straight_layout()).shortest_path(), straight_layout().decision_budget);
  EXPECT_EQ(Gridworld(straight_layout()).shortest_path(4), 30);
  EXPECT_EQ(Gridworld(slalom_layout()).shortest_path(4), -1);
  EXPECT_EQ(Gridworld(combined_layout()).shortest_path(4), -1);
  EXPECT_GT(Gridworld(combined_layout()).shortest_path(), combined_layout().decision_budget);
}

TEST(Gridworld, SpecsAndDeterministicMoves) {
  Gridworld env(slalom_layout());
  EXPECT_EQ(env.discrete_actions(), 4);
  EXPECT_EQ(env.action_spec().size(), 1);
  EXPECT_EQ(env.observation_spec().size(), 2);
  Vector obs = env.reset(123);
  EXPECT_EQ(obs[0], 0.0f);
  EXPECT_EQ(obs[1], 0.0f);
  StepResult r = env.step(move(Gridworld::kUp));  // a wall: stays, still costs 1
  EXPECT_EQ(r.observation, obs);
  EXPECT_DOUBLE_EQ(r.reward, -1.0);
  r = env.step(move(Gridworld::kRight));
  EXPECT_EQ(r.observation[1], 1.0f);
  EXPECT_EQ(env.state_index(r.observation), 1);
  EXPECT_EQ(env.discrete_states(), 30);
  EXPECT_THROW(env.state_index(Vector::Constant(2, 7.0f)), InvalidInput);  // off the grid
  EXPECT_THROW(env.state_index(Vector::Constant(2, 0.5f)), InvalidInput);  // not a cell
}

TEST(Gridworld, ReachingTheGoalIsTerminal) {
  Gridworld env(straight_layout());
  env.reset();
  StepResult r;
  for (int i = 0; i < 30; ++i) {
    EXPECT_FALSE(r.terminal);
    r = env.step(move(Gridworld::kRight));
  }
  EXPECT_TRUE(r.terminal);
  EXPECT_FALSE(r.truncated);
}

TEST(Gridworld, StepLimitTruncates) {
  Gridworld env(straight_layout());
  env.reset();
  StepResult r;
  for (int i = 0; i < Gridworld::kMaxSteps; ++i) r = env.step(move(Gridworld::kLeft));
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminal);
}

TEST(Gridworld, RejectsMovesThatAreNotAnIndex) {
  Gridworld env(straight_layout());
  env.reset();
  EXPECT_THROW(env.step(move(4)), InvalidInput);
  EXPECT_THROW(env.step(Vector::Constant(1, 1.5f)), InvalidInput);
  EXPECT_THROW(env.step(Vector::Constant(1, std::numeric_limits<float>::quiet_NaN())), InvalidInput);
  EXPECT_THROW(env.step(Vector::Zero(2)), InvalidInput);
}

TEST(Gridworld, RegisteredByName) {
  for (const char* name : {"Gridworld-Straight", "Gridworld-Slalom", "Gridworld-Combined"}) {
    EXPECT_EQ(make_env(name)->name(), name);
  }
}

}  // namespace
}  // namespace tla
