#include "tla_core/envs/decision_budget.h"

#include "tla_core/envs/env.h"

namespace tla {

DecisionBudget::DecisionBudget(int budget, double penalty) : budget_(budget), penalty_(penalty), left_(budget) {}

void DecisionBudget::apply(bool decision, StepResult& result) {
  if (!bounded() || !decision || left_ == 0) return;
  --left_;
  if (left_ > 0 || result.terminal) return;
  result.terminal = true;
  result.truncated = false;
  result.reward += penalty_;
}

}  // namespace tla
