// The checks every input vector gets before it is used: its size and that every value is finite,
// with a message naming the field (a node's message or a learner's record).
#pragma once

#include <cstddef>
#include <string>

#include "tla_core/common/types.h"

namespace tla {

// Throws InvalidInput unless values holds `expected` finite values: "<field>: expected N values,
// got M" or "<field>[i]: expected a finite number, got x".
void check_values(const float* values, std::size_t size, int expected, const std::string& field);
inline void check_vector(const Vector& v, int expected, const std::string& field) {
  check_values(v.data(), static_cast<std::size_t>(v.size()), expected, field);
}

}  // namespace tla
