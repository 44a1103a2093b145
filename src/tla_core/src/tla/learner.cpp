#include "tla_core/tla/learner.h"

namespace tla {

std::uint64_t Learner::expected_version(std::uint64_t total_steps, std::uint64_t start_steps) {
  return total_steps > start_steps ? total_steps - start_steps : 0;
}

}  // namespace tla
