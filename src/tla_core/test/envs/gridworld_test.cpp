#include "tla_core/envs/gridworld.h"

#include <gtest/gtest.h>

#include <deque>
#include <limits>
#include <map>

#include "tla_core/common/error.h"
#include "tla_core/envs/registry.h"

namespace tla {
namespace {

Vector move(int m) { return Vector::Constant(1, static_cast<float>(m)); }

// Fewest env steps to the goal when every move is repeated `repeat` times (the repetition stops
// at the goal), by breadth-first search over the agent's cells.
int shortest_path_with_repeat(const GridLayout& layout, int repeat) {
  std::map<std::pair<int, int>, int> steps_to;
  Gridworld env(layout);
  const Vector start = env.reset();
  std::deque<Vector> frontier{start};
  steps_to[{static_cast<int>(start[0]), static_cast<int>(start[1])}] = 0;
  int best = std::numeric_limits<int>::max();
  // Costs differ per macro-move (a repetition stops at the goal), so a cell is re-expanded
  // whenever a cheaper way to it is found.
  while (!frontier.empty()) {
    const Vector cell = frontier.front();
    frontier.pop_front();
    const int cost = steps_to[{static_cast<int>(cell[0]), static_cast<int>(cell[1])}];
    for (int m = 0; m < 4; ++m) {
      int r = static_cast<int>(cell[0]), c = static_cast<int>(cell[1]);
      int taken = 0;
      bool goal = false;
      for (int k = 0; k < repeat && !goal; ++k) {
        const int dr[4] = {-1, 0, 1, 0}, dc[4] = {0, 1, 0, -1};
        const int nr = r + dr[m], nc = c + dc[m];
        if (nr >= 0 && nr < static_cast<int>(layout.rows.size()) && nc >= 0 &&
            nc < static_cast<int>(layout.rows[0].size()) && layout.rows[nr][nc] != '#') {
          r = nr;
          c = nc;
        }
        ++taken;
        goal = layout.rows[r][c] == 'G';
      }
      if (goal) {
        best = std::min(best, cost + taken);
        continue;
      }
      const auto key = std::make_pair(r, c);
      if (!steps_to.count(key) || steps_to[key] > cost + taken) {
        steps_to[key] = cost + taken;
        Vector next(2);
        next << static_cast<float>(r), static_cast<float>(c);
        frontier.push_back(next);
      }
    }
  }
  return best;
}

TEST(Gridworld, OptimalPathLengthsMatchThePaper) {
  EXPECT_EQ(Gridworld(straight_layout()).shortest_path(), 30);
  EXPECT_EQ(Gridworld(slalom_layout()).shortest_path(), 15);
  EXPECT_EQ(slalom_layout().decision_budget, 15);
  EXPECT_EQ(Gridworld(combined_layout()).shortest_path(), 30 + 15 + 30);
  EXPECT_EQ(combined_layout().decision_budget, 60);
  EXPECT_EQ(straight_layout().budget_penalty, -50.0);
  EXPECT_EQ(slalom_layout().budget_penalty, -50.0);
  EXPECT_EQ(combined_layout().budget_penalty, -100.0);
}

// The facts the paper's results rest on: one step per decision cannot finish Straight within 15
// decisions; repeating every action 4 times finishes Straight optimally but not Slalom.
TEST(Gridworld, LayoutsSeparateTheAgentsAsThePaperDescribes) {
  EXPECT_GT(Gridworld(straight_layout()).shortest_path(), straight_layout().decision_budget);
  EXPECT_EQ(shortest_path_with_repeat(straight_layout(), 4), 30);
  EXPECT_GT(shortest_path_with_repeat(slalom_layout(), 4), 15);
  EXPECT_GT(shortest_path_with_repeat(combined_layout(), 4), 75);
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
  EXPECT_EQ(env.state_count(), 25);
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
