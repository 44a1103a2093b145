#include "tla_core/tla/tabular_learner.h"

#include <gtest/gtest.h>

#include "tla_core/agents/q_table.h"
#include "tla_core/common/error.h"
#include "tla_core/envs/gridworld.h"
#include "tla_core/run/trainer.h"

namespace tla {
namespace {

Vector cell(int row, int col) {
  Vector v(2);
  v << static_cast<float>(row), static_cast<float>(col);
  return v;
}

StepRecord record(std::uint64_t total_step, int step, const Vector& state, int action, const Vector& next, double reward,
                  bool terminal = false) {
  StepRecord r;
  r.step = step;
  r.total_step = total_step;
  r.window_start = true;
  r.state = state;
  r.slow_action = Vector::Constant(1, 0.0f);
  r.action = Vector::Constant(1, static_cast<float>(action));
  r.reward = reward;
  r.next_state = next;
  r.terminal = terminal;
  return r;
}

TabularConfig q_learning() {
  TabularConfig c;
  c.layers = Layers{false, false, true};
  c.learning_rate = 0.5f;
  c.discount = 0.9f;
  return c;
}

TrainResult train(const std::string& env, const std::string& algo, std::uint64_t steps) {
  const TrainConfig config = resolve_config(std::string(TLA_CONFIG_DIR) + "/" + env + ".yaml",
                                            {"algo=" + algo, "steps=" + std::to_string(steps), "seed=0"});
  Trainer trainer(config, "");
  return trainer.run([](const std::string&) {});
}

}  // namespace

// Worked by hand, alpha 0.5, discount 0.9, Q = 0 at first: moving right from (0,0) to (0,1)
// with reward -1 gives Q = 0.5·(-1 + 0.9·0) = -0.5; then (0,1) -> goal (terminal, -1):
// Q = -0.5; then (0,0) -> (0,1) again: -0.5 + 0.5·(-1 + 0.9·max Q(0,1) - (-0.5)) with
// max Q(0,1) = 0 (its other actions are untried) = -0.75.
TEST(TabularLearner, QLearningStepsByHand) {
  TabularLearner learner(std::make_shared<Gridworld>(straight_layout()), q_learning());
  learner.observe(record(0, 0, cell(0, 0), Gridworld::kRight, cell(0, 1), -1.0));
  EXPECT_FLOAT_EQ(q_value(learner.fast_actor(), 0, Gridworld::kRight), -0.5f);
  learner.observe(record(1, 1, cell(0, 1), Gridworld::kRight, cell(0, 2), -1.0, true));
  EXPECT_FLOAT_EQ(q_value(learner.fast_actor(), 1, Gridworld::kRight), -0.5f);
  learner.observe(record(2, 0, cell(0, 0), Gridworld::kRight, cell(0, 1), -1.0));
  EXPECT_FLOAT_EQ(q_value(learner.fast_actor(), 0, Gridworld::kRight), -0.75f);
  EXPECT_EQ(learner.version(), 3u);
  EXPECT_EQ(learner.stored().fast, 3u);
  EXPECT_EQ(learner.stored().slow, 0u);
  EXPECT_GT(learner.stats().update_seconds, 0.0);  // the logs' split counts these updates too
}

TEST(TabularLearner, RejectsStatesOffTheGridAndActionsThatAreNotIndices) {
  TabularLearner learner(std::make_shared<Gridworld>(straight_layout()), q_learning());
  EXPECT_THROW(learner.observe(record(0, 0, cell(3, 0), 1, cell(0, 1), -1.0)), InvalidInput);
  EXPECT_THROW(learner.observe(record(0, 0, cell(0, 0), 4, cell(0, 1), -1.0)), InvalidInput);
  StepRecord fractional = record(0, 0, cell(0, 0), 1, cell(0, 1), -1.0);
  fractional.action[0] = 0.5f;
  EXPECT_THROW(learner.observe(fractional), InvalidInput);
  EXPECT_EQ(learner.version(), 0u);  // nothing learned from them
}

// Decisions as the reference counts them, on whole episodes of the trainer: Q-learning one per
// step, extended-action Q-learning one per 4-step window; tables cost no MACs.
TEST(TabularLearner, DecisionCountsOfTheTabularAgents) {
  for (const EpisodeSummary& e : train("Gridworld-Straight", "q", 400).episodes) {
    EXPECT_EQ(e.decisions, e.length);
    EXPECT_EQ(e.macs, 0u);
  }
  for (const EpisodeSummary& e : train("Gridworld-Straight", "q_ea", 400).episodes) {
    EXPECT_EQ(e.decisions, (e.length + 3) / 4);
    EXPECT_EQ(e.fast_steps, 0);
  }
}

// The paper's Straight result: Q-learning cannot reach the goal 30 moves away with 15 decisions
// (it ends every episode with the budget penalty: -15 - 50), and TLA learns the optimal return.
TEST(TabularLearner, QLearningFailsStraightUnderTheBudget) {
  const TrainResult q = train("Gridworld-Straight", "q", 30000);
  EXPECT_DOUBLE_EQ(q.evaluations.back().return_mean, -65.0);
  EXPECT_DOUBLE_EQ(q.evaluations.back().decisions, 15.0);
}

// Tabular TLA reaches the optimal return of every gridworld within its config's steps (seed 0),
// with fewer decisions than one per step.
TEST(TabularLearner, TlaReachesTheOptimumOfEveryGridworld) {
  const struct {
    const char* env;
    double optimum;
  } grids[] = {{"Gridworld-Straight", -30.0}, {"Gridworld-Slalom", -15.0}, {"Gridworld-Combined", -75.0}};
  for (const auto& grid : grids) {
    const TrainConfig config = resolve_config(std::string(TLA_CONFIG_DIR) + "/" + grid.env + ".yaml", {"seed=0"});
    Trainer trainer(config, "");
    const EvaluationResult final_eval = trainer.run([](const std::string&) {}).evaluations.back();
    EXPECT_DOUBLE_EQ(final_eval.return_mean, grid.optimum) << grid.env;
    EXPECT_LT(final_eval.decisions, -grid.optimum) << grid.env;
  }
}

TEST(TabularLearner, ExtendedActionsNeverReachTheSlalomGoal) {
  const TrainResult ea = train("Gridworld-Slalom", "q_ea", 5000);
  for (const EvaluationResult& e : ea.evaluations) EXPECT_LT(e.return_mean, -50.0);  // always the budget penalty
}

}  // namespace tla
