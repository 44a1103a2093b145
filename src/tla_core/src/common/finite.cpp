#include "tla_core/common/finite.h"

#include <cmath>
#include <cstdint>
#include <cstring>

namespace tla {
namespace {

// Infinities and NaNs are the floats whose exponent bits are all set.
constexpr std::uint32_t kExponent = 0x7f800000u;

}  // namespace

bool all_finite(const float* values, std::size_t size) {
  // The largest exponent seen, with no branch inside the loop: the compiler turns it into a
  // vector maximum over whole registers.
  std::uint32_t largest = 0;
  for (std::size_t i = 0; i < size; ++i) {
    std::uint32_t bits;
    std::memcpy(&bits, values + i, sizeof(bits));
    const std::uint32_t exponent = bits & kExponent;
    largest = exponent > largest ? exponent : largest;
  }
  return largest != kExponent;
}

std::size_t first_non_finite(const float* values, std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) {
    if (!std::isfinite(values[i])) return i;
  }
  return size;
}

}  // namespace tla
