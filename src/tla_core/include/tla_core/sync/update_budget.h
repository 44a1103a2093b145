// The asynchronous learner's rate limit: its updates may not run ahead of the data. After
// `transitions` steps stored it may have run at most updates_per_step × (transitions −
// start_steps) updates, none before start_steps (sync mode's schedule at updates_per_step 1).
#pragma once

#include <cstdint>

namespace tla {

class UpdateBudget {
 public:
  // Throws InvalidInput naming updates_per_step unless it is finite and > 0.
  UpdateBudget(double updates_per_step, std::uint64_t start_steps);

  std::uint64_t allowed(std::uint64_t transitions) const;
  bool may_update(std::uint64_t updates, std::uint64_t transitions) const { return updates < allowed(transitions); }
  // The update-to-data ratio reached: updates per step stored from start_steps on (0 before).
  double ratio(std::uint64_t updates, std::uint64_t transitions) const;
  double updates_per_step() const { return updates_per_step_; }

 private:
  double updates_per_step_;
  std::uint64_t start_steps_;
};

}  // namespace tla
