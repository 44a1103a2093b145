// Checks that a block of floats holds no infinity or NaN, fast enough to run on every set of
// weights a node receives (a 400-300 network is 122,000 floats): std::isfinite with an early
// return runs one value at a time, this reads whole vectors.
#pragma once

#include <cstddef>

namespace tla {

bool all_finite(const float* values, std::size_t size);
// The index of the first infinity or NaN, or size if there is none.
std::size_t first_non_finite(const float* values, std::size_t size);

}  // namespace tla
