#include "tla_core/sync/update_budget.h"

#include <cmath>
#include <string>

#include "tla_core/common/error.h"

namespace tla {

UpdateBudget::UpdateBudget(double updates_per_step, std::uint64_t start_steps)
    : updates_per_step_(updates_per_step), start_steps_(start_steps) {
  if (!std::isfinite(updates_per_step) || updates_per_step <= 0.0) {
    throw InvalidInput("updates_per_step: expected a number > 0, got " + std::to_string(updates_per_step));
  }
}

std::uint64_t UpdateBudget::allowed(std::uint64_t transitions) const {
  if (transitions <= start_steps_) return 0;
  return static_cast<std::uint64_t>(std::floor(updates_per_step_ * static_cast<double>(transitions - start_steps_)));
}

double UpdateBudget::ratio(std::uint64_t updates, std::uint64_t transitions) const {
  if (transitions <= start_steps_) return 0.0;
  return static_cast<double>(updates) / static_cast<double>(transitions - start_steps_);
}

}  // namespace tla
