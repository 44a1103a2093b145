#include "tla_core/replay/replay_buffer.h"

#include <gtest/gtest.h>

#include <set>

#include "tla_core/common/archive.h"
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

namespace {

void add_numbered(ReplayBuffer& buffer, int from, int to) {
  for (int i = from; i < to; ++i) {
    buffer.add(Vector::Constant(2, static_cast<float>(i)), Vector::Constant(1, -static_cast<float>(i)),
               Vector::Constant(2, static_cast<float>(i) + 0.5f), static_cast<float>(i) * 0.1f, i % 3 == 0, i % 2);
  }
}

void expect_same_samples(const ReplayBuffer& a, const ReplayBuffer& b) {
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.added(), b.added());
  Rng ra(9), rb(9);
  TransitionBatch x, y;
  a.sample(64, ra, x);
  b.sample(64, rb, y);
  EXPECT_EQ(x.state, y.state);
  EXPECT_EQ(x.action, y.action);
  EXPECT_EQ(x.next_state, y.next_state);
  EXPECT_EQ(x.reward, y.reward);
  EXPECT_EQ(x.not_done, y.not_done);
  EXPECT_EQ(x.choice, y.choice);
}

}  // namespace

// Saved in pieces, as a checkpoint's segments, and loaded into a new buffer: the same slots, so
// the same samples, also after the ring has wrapped.
TEST(ReplayBuffer, EntriesSavedInPiecesLoadBackIntoTheirSlots) {
  ReplayBuffer original(2, 1, 10);
  add_numbered(original, 0, 7);
  ArchiveWriter first;
  original.save_entries(0, 7, first);
  add_numbered(original, 7, 23);  // wraps twice
  ArchiveWriter second;
  original.save_entries(13, 23, second);  // what the ring still holds
  ArchiveWriter rejected;
  EXPECT_THROW(original.save_entries(12, 23, rejected), InvalidInput);  // 12 was overwritten

  ReplayBuffer restored(2, 1, 10);
  ArchiveReader in(second.bytes(), "segment");
  restored.load_entries(in);
  EXPECT_TRUE(in.done());
  EXPECT_TRUE(restored.loaded_completely());
  expect_same_samples(original, restored);

  ReplayBuffer partial(2, 1, 10);
  ArchiveReader early(first.bytes(), "segment");
  partial.load_entries(early);
  EXPECT_TRUE(partial.loaded_completely());
  ArchiveReader later(second.bytes(), "segment");
  EXPECT_THROW(partial.load_entries(later), InvalidInput);  // 7..12 missing
}

TEST(ReplayBuffer, AMissingStartIsNotComplete) {
  ReplayBuffer original(2, 1, 10);
  add_numbered(original, 0, 8);
  ArchiveWriter tail;
  original.save_entries(3, 8, tail);
  ReplayBuffer restored(2, 1, 10);
  ArchiveReader in(tail.bytes(), "segment");
  restored.load_entries(in);
  EXPECT_FALSE(restored.loaded_completely());  // 0..2 are held but were not loaded
}

TEST(ReplayBuffer, EntriesOfAnotherShapeAreRejected) {
  ReplayBuffer original(2, 1, 10);
  add_numbered(original, 0, 4);
  ArchiveWriter out;
  original.save_entries(0, 4, out);
  ReplayBuffer other(3, 1, 10);
  ArchiveReader in(out.bytes(), "segment");
  EXPECT_THROW(other.load_entries(in), InvalidInput);
}

}  // namespace tla
