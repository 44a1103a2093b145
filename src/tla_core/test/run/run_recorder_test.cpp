#include "tla_core/run/run_recorder.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "tla_core/common/archive.h"
#include "tla_core/common/durable_file.h"

namespace tla {
namespace {

namespace fs = std::filesystem;

std::string temp_dir(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("tla_recorder_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

// An evaluation's episodes share its step, `at`.
EpisodeSummary episode(std::uint64_t id, bool evaluation, double ret, std::uint64_t at) {
  EpisodeSummary e;
  e.episode = id;
  e.evaluation = evaluation;
  e.total_steps = at;
  e.episode_return = ret;
  e.length = 200;
  e.decisions = 33;
  e.jerk = 0.1;
  return e;
}

TEST(RunRecorder, WritesEpisodesAndOneRowPerEvaluation) {
  const std::string dir = temp_dir("rows");
  RunRecorder recorder(2, {-100.0, 0.0}, dir);
  EXPECT_FALSE(recorder.add(episode(0, true, -50.0, 10), 1.0));
  EXPECT_TRUE(recorder.add(episode(1, true, -30.0, 10), 2.0));
  EXPECT_EQ(recorder.last_evaluation().return_mean, -40.0);
  EXPECT_FALSE(recorder.add(episode(2, false, -90.0, 20), 3.0));
  const std::string progress = read_file(dir + "/progress.csv");
  EXPECT_EQ(progress.substr(0, progress.find('\n')), csv_header().substr(0, csv_header().size() - 1));
  EXPECT_EQ(std::count(progress.begin(), progress.end(), '\n'), 2);
  EXPECT_EQ(progress.find("wall"), std::string::npos);  // wall times go to timing.csv
  EXPECT_EQ(read_file(dir + "/timing.csv"), "total_steps,wall_seconds\n10,2.00\n");
  const std::string episodes = read_file(dir + "/episodes.csv");
  EXPECT_EQ(std::count(episodes.begin(), episodes.end(), '\n'), 4);
  fs::remove_all(dir);
}

// A recorder restored from a checkpoint rewrites the files to what they held then (whatever
// rows came after) and goes on as the one saved.
TEST(RunRecorder, ARestoredRecorderWritesWhatTheSavedOneWould) {
  const std::string straight_dir = temp_dir("straight"), resumed_dir = temp_dir("resumed");
  RunRecorder straight(2, {-100.0, 0.0}, straight_dir);
  RunRecorder before(2, {-100.0, 0.0}, resumed_dir);
  for (RunRecorder* r : {&straight, &before}) {
    r->add(episode(0, true, -50.0, 10), 1.0);
    r->add(episode(1, true, -30.0, 10), 2.0);
    r->add(episode(2, false, -90.0, 20), 3.0);
  }
  ArchiveWriter out;
  before.save(out);
  before.add(episode(3, true, -1.0, 40), 4.0);  // lost with the process that wrote it
  before.add(episode(4, true, -2.0, 40), 5.0);

  RunRecorder resumed(2, {-100.0, 0.0}, resumed_dir);
  ArchiveReader in(out.bytes(), "state.bin");
  resumed.restore(in);
  EXPECT_TRUE(in.done());
  EXPECT_EQ(resumed.evaluations().size(), 1u);
  for (RunRecorder* r : {&straight, &resumed}) {
    r->add(episode(3, true, -20.0, 40), 4.0);
    r->add(episode(4, true, -10.0, 40), 5.0);
  }
  for (const char* file : {"/episodes.csv", "/progress.csv", "/timing.csv"}) {
    EXPECT_EQ(read_file(resumed_dir + file), read_file(straight_dir + file)) << file;
  }
  EXPECT_EQ(resumed.last_evaluation().auc, straight.last_evaluation().auc);
  fs::remove_all(straight_dir);
  fs::remove_all(resumed_dir);
}

}  // namespace
}  // namespace tla
