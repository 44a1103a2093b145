// The Decision-Bounded MDP: a per-episode budget of decisions around any env. The agent's
// decisions (as its algorithm counts them, flagged on each executed action) are charged; the
// step on which the last decision is spent ends the episode as terminal, with the configured
// penalty added to that step's reward, unless the env ended the episode itself on that step
// (reaching the goal with the last decision is a success, not a penalty).
#pragma once

namespace tla {

struct StepResult;

class DecisionBudget {
 public:
  // budget < 0: unbounded (nothing is charged, nothing ends).
  DecisionBudget(int budget = -1, double penalty = 0.0);

  bool bounded() const { return budget_ >= 0; }
  // Decisions left in this episode; -1 when unbounded.
  int left() const { return bounded() ? left_ : -1; }
  void reset() { left_ = budget_; }
  // Charges the step's decision (if it took one) and ends the episode when the budget is spent.
  void apply(bool decision, StepResult& result);

 private:
  int budget_;
  double penalty_;
  int left_;
};

}  // namespace tla
