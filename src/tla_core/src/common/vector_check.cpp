#include "tla_core/common/vector_check.h"

#include <cmath>

#include "tla_core/common/error.h"

namespace tla {

void check_values(const float* values, std::size_t size, int expected, const std::string& field) {
  if (size != static_cast<std::size_t>(expected)) {
    throw InvalidInput(field + ": expected " + std::to_string(expected) + " values, got " + std::to_string(size));
  }
  for (std::size_t i = 0; i < size; ++i) {
    if (!std::isfinite(values[i])) {
      throw InvalidInput(field + "[" + std::to_string(i) + "]: expected a finite number, got " +
                         std::to_string(values[i]));
    }
  }
}

}  // namespace tla
