#include "tla_core/envs/gridworld.h"

#include <cmath>
#include <deque>

#include "tla_core/common/error.h"

namespace tla {
namespace {

constexpr int kRowDelta[4] = {-1, 0, 1, 0};  // up, right, down, left
constexpr int kColDelta[4] = {0, 1, 0, -1};

}  // namespace

GridLayout straight_layout() {
  // A corridor of 30 moves: S, 29 free cells, G.
  return {"Gridworld-Straight", {"S" + std::string(29, '.') + "G"}, 15, -50.0};
}

GridLayout slalom_layout() {
  // Horizontal corridors (5, 3 and 3 moves) joined by turns of 2 moves; the only path is
  // 5 + 2 + 3 + 2 + 3 = 15 moves. The middle corridor runs one cell past its turn (column 1), so
  // repeating "left" 4 times from its right end overshoots the turn at column 2, and no sequence
  // of 4-fold repetitions ever reaches the goal.
  return {"Gridworld-Slalom",
          {
              "S.....",
              "#####.",
              "#.....",
              "##.###",
              "##...G",
          },
          15,
          -50.0};
}

GridLayout combined_layout() {
  // Straight (33 moves along row 0), the slalom's two turns (2 down, 3 left past a one-cell
  // overshoot, 2 down), then straight again (35 moves along row 4): 75 moves, more than the
  // budget of 60 single-step decisions, and unreachable with 4-fold repetitions only.
  const int width = 66;
  std::vector<std::string> rows(5, std::string(width, '#'));
  for (int c = 0; c <= 33; ++c) rows[0][c] = '.';
  rows[0][0] = 'S';
  rows[1][33] = '.';
  for (int c = 29; c <= 33; ++c) rows[2][c] = '.';
  rows[3][30] = '.';
  for (int c = 30; c < width; ++c) rows[4][c] = '.';
  rows[4][width - 1] = 'G';
  return {"Gridworld-Combined", rows, 60, -100.0};
}

Gridworld::Gridworld(GridLayout layout) : layout_(std::move(layout)) {
  height_ = static_cast<int>(layout_.rows.size());
  width_ = height_ > 0 ? static_cast<int>(layout_.rows[0].size()) : 0;
  for (int r = 0; r < height_; ++r) {
    for (int c = 0; c < width_; ++c) {
      if (layout_.rows[r][c] == 'S') {
        start_row_ = r;
        start_col_ = c;
      }
    }
  }
  observation_spec_.low = Vector::Zero(2);
  observation_spec_.high = Vector(2);
  observation_spec_.high << static_cast<float>(height_ - 1), static_cast<float>(width_ - 1);
  action_spec_.low = Vector::Zero(1);
  action_spec_.high = Vector::Constant(1, 3.0f);
  reset();
}

Vector Gridworld::reset(std::uint64_t) { return reset(); }  // deterministic: the seed changes nothing

void Gridworld::set_random_state(const std::string& state) {
  if (!state.empty()) throw InvalidInput("random state: a gridworld has none, got " + std::to_string(state.size()) + " bytes");
}

Vector Gridworld::reset() {
  row_ = start_row_;
  col_ = start_col_;
  steps_ = 0;
  Vector obs;
  observe(obs);
  return obs;
}

bool Gridworld::free(int row, int col) const {
  return row >= 0 && row < height_ && col >= 0 && col < width_ && layout_.rows[row][col] != '#';
}

const StepResult& Gridworld::step(const Vector& action) {
  validate_action(action, action_spec_);
  const float index = action[0];
  if (index != std::floor(index) || index < 0.0f || index > 3.0f) {
    throw InvalidInput("action[0]: expected a move index 0..3 (up, right, down, left), got " + std::to_string(index));
  }
  const int move = static_cast<int>(index);
  const int row = row_ + kRowDelta[move];
  const int col = col_ + kColDelta[move];
  if (free(row, col)) {  // into a wall: the agent stays, and the transition still costs 1
    row_ = row;
    col_ = col;
  }
  ++steps_;
  StepResult& result = result_;
  result.reward = -1.0;
  result.terminal = layout_.rows[row_][col_] == 'G';
  result.truncated = !result.terminal && steps_ >= kMaxSteps;
  observe(result.observation);
  return result;
}

int Gridworld::state_index(const Vector& observation) const {
  const bool cell = observation.size() == 2 && observation[0] >= 0 && observation[0] < height_ &&
                    observation[1] >= 0 && observation[1] < width_ &&
                    observation[0] == std::floor(observation[0]) && observation[1] == std::floor(observation[1]);
  if (!cell) {
    throw InvalidInput("state: expected (row, column) of a cell of the " + std::to_string(height_) + "x" +
                       std::to_string(width_) + " grid " + layout_.name);
  }
  return static_cast<int>(observation[0]) * width_ + static_cast<int>(observation[1]);
}

int Gridworld::shortest_path(int repeat) const {
  // Label-correcting search over cells: a macro-move costs up to `repeat` steps, so a cell is
  // expanded again whenever a cheaper way to it turns up.
  std::vector<int> distance(discrete_states(), -1);
  std::deque<std::pair<int, int>> frontier{{start_row_, start_col_}};
  distance[start_row_ * width_ + start_col_] = 0;
  int best = -1;
  while (!frontier.empty()) {
    const auto [r0, c0] = frontier.front();
    frontier.pop_front();
    const int cost = distance[r0 * width_ + c0];
    for (int m = 0; m < 4; ++m) {
      int r = r0, c = c0, taken = 0;
      bool goal = false;
      while (taken < repeat && !goal) {
        if (free(r + kRowDelta[m], c + kColDelta[m])) {
          r += kRowDelta[m];
          c += kColDelta[m];
        }
        ++taken;
        goal = layout_.rows[r][c] == 'G';
      }
      if (goal) {
        if (best < 0 || cost + taken < best) best = cost + taken;
        continue;
      }
      int& known = distance[r * width_ + c];
      if (known < 0 || cost + taken < known) {
        known = cost + taken;
        frontier.emplace_back(r, c);
      }
    }
  }
  return best;
}

void Gridworld::observe(Vector& out) const {
  out.resize(2);
  out << static_cast<float>(row_), static_cast<float>(col_);
}

}  // namespace tla
