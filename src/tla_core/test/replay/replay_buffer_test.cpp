#include "tla_core/replay/replay_buffer.h"

#include <gtest/gtest.h>

#include <set>

#include "tla_core/common/error.h"

namespace tla {

TEST(ReplayBuffer, StoresFloat32AndWrapsAround) {
  ReplayBuffer buffer(2, 1, 3);
  for (int i = 0; i < 5; ++i) {
    buffer.add(Vector::Constant(2, static_cast<float>(i)), Vector::Constant(1, static_cast<float>(-i)),
               Vector::Constant(2, static_cast<float>(i + 1)), static_cast<float>(10 * i), i == 4, i % 2);
  }
  EXPECT_EQ(buffer.size(), 3u);
  EXPECT_EQ(buffer.memory_bytes(), 3 * (2 + 1 + 2 + 1 + 1) * sizeof(float) + 3 * sizeof(std::int32_t));
  Rng rng(1);
  TransitionBatch batch;
  buffer.sample(200, rng, batch);
  std::set<int> seen;
  for (int b = 0; b < 200; ++b) {
    const int i = static_cast<int>(batch.state(0, b));
    seen.insert(i);
    EXPECT_GE(i, 2);  // 0 and 1 were overwritten
    EXPECT_EQ(batch.action(0, b), -i);
    EXPECT_EQ(batch.next_state(1, b), i + 1);
    EXPECT_EQ(batch.reward(0, b), 10 * i);
    EXPECT_EQ(batch.not_done(0, b), i == 4 ? 0.0f : 1.0f);
    EXPECT_EQ(batch.choice[b], i % 2);
  }
  EXPECT_EQ(seen.size(), 3u);
}

TEST(ReplayBuffer, EmptyBufferCannotBeSampled) {
  ReplayBuffer buffer(1, 1, 4);
  Rng rng(1);
  TransitionBatch batch;
  EXPECT_THROW(buffer.sample(4, rng, batch), InvalidInput);
  EXPECT_THROW(ReplayBuffer(1, 1, 0), InvalidInput);
}

}  // namespace tla
