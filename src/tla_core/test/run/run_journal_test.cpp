#include "tla_core/run/run_journal.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "tla_core/common/durable_file.h"
#include "tla_core/common/error.h"
#include "tla_core/run/components.h"

namespace tla {
namespace {

namespace fs = std::filesystem;

std::string temp_dir(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("tla_journal_" + name);
  fs::remove_all(dir);
  return dir.string();
}

TrainConfig small_config() {
  return resolve_config("", {"env=Pendulum-v1", "steps=20", "eval_episodes=2", "hidden=8,8", "batch_size=4",
                             "start_steps=10", "replay_capacity=100"});
}

EpisodeSummary evaluation_episode(std::uint64_t id, std::uint64_t at, double ret) {
  EpisodeSummary e;
  e.episode = id;
  e.evaluation = true;
  e.total_steps = at;
  e.episode_return = ret;
  e.length = 200;
  return e;
}

TEST(RunJournal, WritesEachEvaluationsWeightsAndTheEndOfTheRun) {
  const std::string dir = temp_dir("files");
  const TrainConfig config = small_config();
  const auto learner = make_learner(config);
  RunJournal journal(config, dir);
  EXPECT_TRUE(fs::exists(dir + "/config.yaml"));
  EXPECT_FALSE(journal.add_episode(evaluation_episode(0, 10, -100.0), 1.0, *learner));
  const auto line = journal.add_episode(evaluation_episode(1, 10, -200.0), 2.0, *learner);
  ASSERT_TRUE(line);
  EXPECT_EQ(*line, "evaluation at 10 steps: return -150.00 (std 50.00), decisions 0.0, fast steps 0.0");
  EXPECT_TRUE(fs::exists(dir + "/checkpoints/step_10/slow.bin"));
  EXPECT_FALSE(journal.ended());
  journal.add_episode(evaluation_episode(2, 20, -90.0), 3.0, *learner);
  journal.add_episode(evaluation_episode(3, 20, -110.0), 4.0, *learner);
  EXPECT_TRUE(journal.ended());
  const std::string table = journal.finish(*learner);
  EXPECT_NE(table.find("Pendulum-v1 seed 0"), std::string::npos);
  EXPECT_EQ(read_file(dir + "/final_evaluation.txt"), table);
  EXPECT_TRUE(fs::exists(dir + "/weights/gate.bin"));
  fs::remove_all(dir);
}

TEST(RunJournal, WithoutARunDirectoryItWritesNothing) {
  const TrainConfig config = small_config();
  const auto learner = make_learner(config);
  RunJournal journal(config, "");
  EXPECT_FALSE(journal.writes());
  journal.add_episode(evaluation_episode(0, 20, -1.0), 1.0, *learner);
  EXPECT_TRUE(journal.add_episode(evaluation_episode(1, 20, -3.0), 1.0, *learner));
  EXPECT_TRUE(journal.ended());
  EXPECT_NE(journal.finish(*learner).find("-2.00"), std::string::npos);
  EXPECT_THROW(journal.write_checkpoint(20, 1.0, "", *learner, OpenEpisodes::kRefused), InvalidInput);
}

// A checkpoint's journal and learner come back as they were, in a journal built anew.
TEST(RunJournal, ResumesFromItsNewestCheckpoint) {
  const std::string dir = temp_dir("resume");
  const TrainConfig config = small_config();
  const auto learner = make_learner(config);
  {
    RunJournal journal(config, dir);
    journal.add_episode(evaluation_episode(0, 10, -100.0), 1.0, *learner);
    journal.add_episode(evaluation_episode(1, 10, -200.0), 2.0, *learner);
    const std::string line = journal.write_checkpoint(10, 2.5, "sim bytes", *learner, OpenEpisodes::kRefused);
    EXPECT_EQ(line.rfind("checkpoint at 10 steps: " + dir + "/resume/step_10 (state ", 0), 0u) << line;
  }
  RunJournal again(config, dir);
  const auto resumed = make_learner(config);
  const auto header = again.resume(*resumed, [](const std::string&) {});
  ASSERT_TRUE(header);
  EXPECT_EQ(header->step, 10u);
  EXPECT_EQ(header->wall_seconds, 2.5);
  EXPECT_EQ(header->sim_state, "sim bytes");
  EXPECT_EQ(again.recorder().episodes().size(), 2u);
  EXPECT_EQ(again.recorder().last_evaluation().return_mean, -150.0);
  fs::remove_all(dir);
}

TEST(RunJournal, ARunWithoutACheckpointResumesFromNothing) {
  const std::string dir = temp_dir("none");
  const TrainConfig config = small_config();
  const auto learner = make_learner(config);
  RunJournal journal(config, dir);
  EXPECT_FALSE(journal.resume(*learner, [](const std::string&) {}));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tla
