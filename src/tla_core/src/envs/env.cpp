#include "tla_core/envs/env.h"

#include <cmath>
#include <string>

#include "tla_core/common/error.h"

namespace tla {

void validate_action(const Vector& action, const BoxSpec& spec) {
  if (action.size() != spec.size()) {
    throw InvalidInput("action: expected " + std::to_string(spec.size()) + " values, got " +
                       std::to_string(action.size()));
  }
  for (int i = 0; i < action.size(); ++i) {
    if (!std::isfinite(action[i])) {
      throw InvalidInput("action[" + std::to_string(i) + "]: expected a finite number, got " +
                         std::to_string(action[i]));
    }
  }
}

int Env::state_index(const Vector&) const {
  throw InvalidInput("env: '" + name() + "' has no discrete states (a tabular agent needs a gridworld)");
}

}  // namespace tla
