#include "tla_core/common/flush_denormals.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace tla {
namespace {

// Kept out of the optimiser's reach, so the product happens at run time.
float multiply(volatile float a, volatile float b) { return a * b; }

TEST(FlushDenormals, DenormalResultsAreZeroInScopeOnly) {
  const float smallest_normal = std::numeric_limits<float>::min();
  ASSERT_EQ(std::fpclassify(multiply(smallest_normal, 0.5f)), FP_SUBNORMAL);
  {
    const FlushDenormals flush;
    EXPECT_EQ(multiply(smallest_normal, 0.5f), 0.0f);
    // A denormal input reads as zero.
    volatile float denormal = std::numeric_limits<float>::denorm_min();
    EXPECT_EQ(multiply(denormal, 1e30f), 0.0f);
    // Normal arithmetic is untouched.
    EXPECT_EQ(multiply(smallest_normal, 2.0f), 2.0f * smallest_normal);
  }
  EXPECT_EQ(std::fpclassify(multiply(smallest_normal, 0.5f)), FP_SUBNORMAL);
}

TEST(FlushDenormals, NestedScopesRestoreInOrder) {
  const float smallest_normal = std::numeric_limits<float>::min();
  {
    const FlushDenormals outer;
    {
      const FlushDenormals inner;
      EXPECT_EQ(multiply(smallest_normal, 0.5f), 0.0f);
    }
    EXPECT_EQ(multiply(smallest_normal, 0.5f), 0.0f);  // still the outer scope's mode
  }
  EXPECT_EQ(std::fpclassify(multiply(smallest_normal, 0.5f)), FP_SUBNORMAL);
}

}  // namespace
}  // namespace tla
