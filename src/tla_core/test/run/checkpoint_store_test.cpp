#include "tla_core/run/checkpoint_store.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tla_core/common/durable_file.h"
#include "tla_core/common/error.h"

namespace tla {
namespace {

namespace fs = std::filesystem;

std::string temp_run_dir() {
  const auto dir = fs::temp_directory_path() /
                   ("tla_checkpoints_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

void add_numbered(ReplayBuffer& buffer, int from, int to) {
  for (int i = from; i < to; ++i) {
    buffer.add(Vector::Constant(2, static_cast<float>(i)), Vector::Constant(1, 0.5f), Vector::Constant(2, 1.0f),
               static_cast<float>(i), false, i % 2);
  }
}

std::vector<float> rewards(const ReplayBuffer& buffer) {
  Rng rng(1);
  TransitionBatch batch;
  buffer.sample(32, rng, batch);
  return std::vector<float>(batch.reward.data(), batch.reward.data() + batch.reward.size());
}

std::vector<std::string> logged;
void log(const std::string& line) { logged.push_back(line); }

TEST(CheckpointStore, WritesOnlyTheNewTransitionsAndRestoresTheBuffers) {
  const std::string run = temp_run_dir();
  ReplayBuffer fast(2, 1, 100), slow(2, 1, 100);
  CheckpointStore store(run);
  add_numbered(fast, 0, 30);
  add_numbered(slow, 0, 5);
  store.write(30, "state at 30", {{"fast", &fast}, {"slow", &slow}});
  add_numbered(fast, 30, 50);
  store.write(50, "state at 50", {{"fast", &fast}, {"slow", &slow}});  // slow: nothing new

  EXPECT_TRUE(fs::exists(run + "/resume/replay/fast_0_30.seg"));
  EXPECT_TRUE(fs::exists(run + "/resume/replay/fast_30_50.seg"));
  EXPECT_TRUE(fs::exists(run + "/resume/replay/slow_0_5.seg"));

  CheckpointStore reader(run);
  const std::optional<Checkpoint> loaded = reader.load_latest(log);
  ASSERT_TRUE(loaded);
  EXPECT_EQ(loaded->step, 50u);
  EXPECT_EQ(loaded->state, "state at 50");
  ReplayBuffer fast_back(2, 1, 100), slow_back(2, 1, 100);
  reader.restore_replay(*loaded, {{"fast", &fast_back}, {"slow", &slow_back}});
  EXPECT_EQ(fast_back.added(), 50u);
  EXPECT_EQ(slow_back.added(), 5u);
  EXPECT_EQ(rewards(fast_back), rewards(fast));
  EXPECT_EQ(rewards(slow_back), rewards(slow));
  fs::remove_all(run);
}

TEST(CheckpointStore, KeepsTheNewestTwoAndTheSegmentsTheyNeed) {
  const std::string run = temp_run_dir();
  ReplayBuffer fast(2, 1, 25);
  CheckpointStore store(run);
  for (int k = 1; k <= 5; ++k) {
    add_numbered(fast, (k - 1) * 10, k * 10);
    store.write(static_cast<std::uint64_t>(k) * 10, "s" + std::to_string(k), {{"fast", &fast}});
  }
  EXPECT_EQ(store.steps_on_disk(), (std::vector<std::uint64_t>{50, 40}));
  // The ring of 25 holds [15, 40) at 40 and [25, 50) at 50: neither needs the segment [0, 10),
  // which goes; the one at 40 still needs [10, 20).
  EXPECT_FALSE(fs::exists(run + "/resume/replay/fast_0_10.seg"));
  EXPECT_TRUE(fs::exists(run + "/resume/replay/fast_10_20.seg"));
  CheckpointStore reader(run);
  const auto loaded = reader.load_latest(log);
  ASSERT_TRUE(loaded);
  ReplayBuffer back(2, 1, 25);
  reader.restore_replay(*loaded, {{"fast", &back}});
  EXPECT_EQ(rewards(back), rewards(fast));
  fs::remove_all(run);
}

// The checkpoint at 10 steps (transitions 0-9 in the buffer), then transitions 10-19 added.
void write_first_checkpoint(CheckpointStore& store, ReplayBuffer& fast) {
  add_numbered(fast, 0, 10);
  store.write(10, "ten", {{"fast", &fast}});
  add_numbered(fast, 10, 20);
}

// A damaged newest checkpoint is reported by file and skipped for the one before; resuming from
// that one removes the damaged one, and the next write goes on from the one resumed.
void expect_fallback_after(const std::function<void(const std::string& run)>& damage, const std::string& what) {
  const std::string run = temp_run_dir();
  ReplayBuffer fast(2, 1, 100);
  {
    CheckpointStore store(run);
    write_first_checkpoint(store, fast);
    store.write(20, "twenty", {{"fast", &fast}});
  }
  damage(run);
  logged.clear();
  CheckpointStore reader(run);
  const auto loaded = reader.load_latest(log);
  ASSERT_TRUE(loaded) << what;
  EXPECT_EQ(loaded->step, 10u) << what;
  ASSERT_EQ(logged.size(), 1u) << what;
  EXPECT_NE(logged[0].find("step_20"), std::string::npos) << logged[0];
  EXPECT_NE(logged[0].find(what), std::string::npos) << logged[0];
  EXPECT_EQ(reader.steps_on_disk(), (std::vector<std::uint64_t>{10})) << what;
  ReplayBuffer back(2, 1, 100);
  reader.restore_replay(*loaded, {{"fast", &back}});
  EXPECT_EQ(back.added(), 10u);
  add_numbered(back, 10, 20);
  reader.write(20, "twenty again", {{"fast", &back}});
  const auto again = CheckpointStore(run).load_latest(log);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->state, "twenty again");
  fs::remove_all(run);
}

TEST(CheckpointStore, ACorruptStateIsSkipped) {
  expect_fallback_after(
      [](const std::string& run) {
        std::fstream f(run + "/resume/step_20/state.bin", std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(2);
        f.put('X');
      },
      "state.bin: checksum mismatch");
}

TEST(CheckpointStore, ATruncatedSegmentIsSkipped) {
  expect_fallback_after(
      [](const std::string& run) { fs::resize_file(run + "/resume/replay/fast_10_20.seg", 40); },
      "fast_10_20.seg: 40 bytes");
}

TEST(CheckpointStore, AMissingSegmentIsSkipped) {
  expect_fallback_after([](const std::string& run) { fs::remove(run + "/resume/replay/fast_10_20.seg"); },
                        "fast_10_20.seg: missing");
}

TEST(CheckpointStore, ACorruptManifestIsSkipped) {
  expect_fallback_after(
      [](const std::string& run) {
        std::string text = read_file(run + "/resume/step_20/MANIFEST");
        text[text.find("step 20") + 5] = '3';
        std::ofstream(run + "/resume/step_20/MANIFEST", std::ios::trunc) << text;
      },
      "MANIFEST: checksum mismatch");
}

TEST(CheckpointStore, AWriteCutShortLeavesThePreviousCheckpoint) {
  for (const std::string stage : {"replay", "state"}) {
    const std::string run = temp_run_dir();
    ReplayBuffer fast(2, 1, 100);
    CheckpointStore store(run);
    write_first_checkpoint(store, fast);
    struct Cut {};
    try {
      store.write(20, "twenty", {{"fast", &fast}}, [&](const char* done) {
        if (stage == done) throw Cut{};  // as if the process ended here
      });
      FAIL();
    } catch (const Cut&) {
    }
    CheckpointStore reader(run);
    const auto loaded = reader.load_latest(log);
    ASSERT_TRUE(loaded) << stage;
    EXPECT_EQ(loaded->step, 10u) << stage;
    EXPECT_FALSE(fs::exists(run + "/resume/step_20")) << stage;
    fs::remove_all(run);
  }
}

TEST(CheckpointStore, NoCheckpointIsNone) {
  const std::string run = temp_run_dir();
  CheckpointStore store(run);
  EXPECT_FALSE(store.load_latest(log));
  fs::remove_all(run);
}

}  // namespace
}  // namespace tla
