#include "tla_ros/pending_by_step.h"

#include <gtest/gtest.h>

namespace tla_ros {
namespace {

TEST(PendingByStep, FindsAndErasesByKey) {
  PendingByStep<int> pending;
  pending.put({0, 6}, 1);
  pending.put({0, 7}, 2);
  ASSERT_NE(pending.find({0, 6}), nullptr);
  EXPECT_EQ(*pending.find({0, 6}), 1);
  pending.erase({0, 6});
  EXPECT_EQ(pending.find({0, 6}), nullptr);
  EXPECT_EQ(pending.size(), 1u);
}

TEST(PendingByStep, ReplacesAValueForTheSameKey) {
  PendingByStep<int> pending;
  pending.put({3, 1}, 1);
  pending.put({3, 1}, 5);
  EXPECT_EQ(pending.size(), 1u);
  EXPECT_EQ(*pending.find({3, 1}), 5);
}

// The graph stalled when evaluation episodes (ids 1, 2) ran in the middle of training episode 0:
// trimming by key order dropped episode 0's newest observation as soon as it arrived.
TEST(PendingByStep, DropsTheOldestArrivalNotTheSmallestKey) {
  PendingByStep<int> pending(4);
  for (std::uint32_t step = 0; step < 4; ++step) pending.put({2, step}, static_cast<int>(step));
  pending.put({0, 12}, 99);
  ASSERT_NE(pending.find({0, 12}), nullptr);
  EXPECT_EQ(*pending.find({0, 12}), 99);
  EXPECT_EQ(pending.find({2, 0}), nullptr);
  EXPECT_EQ(pending.size(), 4u);
}

}  // namespace
}  // namespace tla_ros
