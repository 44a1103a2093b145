// The decision-bounded gridworlds of the paper: deterministic, four actions (up, right, down,
// left), -1 per env transition (bumping into a wall too), the episode ends at the goal.
// Layouts are fixed text drawings ('S' start, 'G' goal, '.' free, '#' wall); see docs/gridworlds.md.
// The observation is (row, column) of the agent; tabular agents index states with state_index().
#pragma once

#include <string>
#include <vector>

#include "tla_core/envs/env.h"

namespace tla {

struct GridLayout {
  std::string name;
  std::vector<std::string> rows;
  int decision_budget = 0;  // the paper's D
  double budget_penalty = 0.0;
};

// The three layouts: Straight (corridor of 30, D = 15), Slalom (optimal path 15 = D),
// Combined (straight, slalom, straight; D = 60).
GridLayout straight_layout();
GridLayout slalom_layout();
GridLayout combined_layout();

class Gridworld final : public Env {
 public:
  enum Move { kUp = 0, kRight = 1, kDown = 2, kLeft = 3 };
  static constexpr int kMaxSteps = 1000;

  explicit Gridworld(GridLayout layout);
  std::string name() const override { return layout_.name; }
  const BoxSpec& observation_spec() const override { return observation_spec_; }
  const BoxSpec& action_spec() const override { return action_spec_; }
  int max_episode_steps() const override { return kMaxSteps; }
  double dt() const override { return 1.0; }
  int discrete_actions() const override { return 4; }
  Vector reset(std::uint64_t seed) override;
  Vector reset() override;
  std::string random_state() const override { return {}; }  // deterministic
  void set_random_state(const std::string& state) override;
  const StepResult& step(const Vector& action) override;

  const GridLayout& layout() const { return layout_; }
  int discrete_states() const override { return width_ * height_; }
  int state_index(const Vector& observation) const override;
  // Fewest env steps from start to goal when every move is repeated `repeat` times (a
  // repetition stops at the goal; bumps into walls still cost a step); -1 if none reaches it.
  int shortest_path(int repeat = 1) const;

 private:
  bool free(int row, int col) const;
  void observe(Vector& out) const;

  GridLayout layout_;
  int width_ = 0;
  int height_ = 0;
  int start_row_ = 0, start_col_ = 0;
  int row_ = 0, col_ = 0;
  int steps_ = 0;
  BoxSpec observation_spec_;
  BoxSpec action_spec_;
  StepResult result_;
};

}  // namespace tla
