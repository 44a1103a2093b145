#include "tla_core/common/finite.h"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

namespace tla {
namespace {

TEST(Finite, FindsEachKindOfNonFiniteValueAnywhere) {
  const float kinds[] = {std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                         std::numeric_limits<float>::quiet_NaN(), -std::numeric_limits<float>::quiet_NaN(),
                         std::numeric_limits<float>::signaling_NaN()};
  // Sizes around the vector widths, and positions in the vector body and in the tail.
  for (const std::size_t size : {1u, 7u, 16u, 17u, 100u, 1003u}) {
    for (const float bad : kinds) {
      for (const std::size_t at : {std::size_t{0}, size / 2, size - 1}) {
        std::vector<float> values(size, 1.5f);
        values[at] = bad;
        EXPECT_FALSE(all_finite(values.data(), size)) << "size " << size << " at " << at;
        EXPECT_EQ(first_non_finite(values.data(), size), at);
      }
    }
  }
}

TEST(Finite, AcceptsEveryFiniteExtreme) {
  const std::vector<float> values = {0.0f,
                                     -0.0f,
                                     std::numeric_limits<float>::max(),
                                     std::numeric_limits<float>::lowest(),
                                     std::numeric_limits<float>::min(),
                                     std::numeric_limits<float>::denorm_min(),
                                     -std::numeric_limits<float>::denorm_min()};
  EXPECT_TRUE(all_finite(values.data(), values.size()));
  EXPECT_EQ(first_non_finite(values.data(), values.size()), values.size());
  EXPECT_TRUE(all_finite(nullptr, 0));
}

}  // namespace
}  // namespace tla
