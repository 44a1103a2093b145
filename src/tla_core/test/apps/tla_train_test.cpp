// tla_train --resume: a run killed at any point (inside an episode, inside a checkpoint's write,
// before its first checkpoint) and resumed ends on the same bytes as the run never stopped:
// final weights, progress.csv, episodes.csv and the final evaluation. The runs are real
// processes of the tla_train binary, ended with SIGKILL.
#include <CLI/Error.hpp>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tla_core/common/durable_file.h"

extern char** environ;

namespace tla {
namespace {

namespace fs = std::filesystem;

// A tla_train process whose standard output the test reads line by line.
class TrainProcess {
 public:
  explicit TrainProcess(const std::vector<std::string>& args) {
    int pipe_fds[2];
    if (::pipe(pipe_fds) != 0) throw std::runtime_error("pipe failed");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
    std::vector<std::string> all = {TLA_TRAIN_BINARY};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, TLA_TRAIN_BINARY, &actions, nullptr, argv.data(), environ) != 0) {
      throw std::runtime_error("cannot start " TLA_TRAIN_BINARY);
    }
    posix_spawn_file_actions_destroy(&actions);
    ::close(pipe_fds[1]);
    out_ = ::fdopen(pipe_fds[0], "r");
  }
  ~TrainProcess() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      wait();
    }
    if (out_) std::fclose(out_);
  }
  // The next line of output, or none at its end.
  std::optional<std::string> line() {
    char buffer[4096];
    if (!std::fgets(buffer, sizeof(buffer), out_)) return std::nullopt;
    output_ += buffer;
    return std::string(buffer);
  }
  // Reads until `count` lines have contained `text`; false if the output ends first.
  bool wait_for(const std::string& text, int count = 1) {
    while (const auto l = line()) {
      if (l->find(text) != std::string::npos && --count == 0) return true;
    }
    return false;
  }
  void kill() { ::kill(pid_, SIGKILL); }
  // The wait status once the process ended (all its output read first).
  int wait() {
    while (line()) {
    }
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    return status;
  }
  const std::string& output() const { return output_; }

 private:
  pid_t pid_ = -1;
  std::FILE* out_ = nullptr;
  std::string output_;
};

struct RunSetup {
  std::string env;
  std::string algo;
  std::vector<std::string> overrides;
  int kill_after_checkpoints;  // the runs are stopped after this many checkpoints
};

const RunSetup kTla{"Pendulum-v1",
                 "tla",
                 // Networks large enough that a run lasts about a second, so the test's kill lands mid-run.
                 {"steps=3000", "start_steps=300", "eval_frequency=500", "eval_episodes=2", "hidden=64,64",
                  "batch_size=64"},
                 2};  // at 600 and at 1000 steps (an evaluation's step and an episode's end at once)

constexpr std::uint64_t kTlaSecondCheckpoint = 1000;

std::string run_dir(const std::string& name) {
  return (fs::temp_directory_path() / ("tla_train_resume_" + name)).string();
}

std::vector<std::string> train_args(const RunSetup& setup, const std::string& dir) {
  std::vector<std::string> args = {"--env", setup.env, "--algo", setup.algo, "--seed", "1", "--run-dir", dir};
  for (const std::string& o : setup.overrides) args.insert(args.end(), {"--set", o});
  return args;
}

void run_to_end(const std::vector<std::string>& args) {
  TrainProcess process(args);
  const int status = process.wait();
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << process.output();
}

// The uninterrupted run of a setup, made once per test binary.
const std::string& reference(const RunSetup& setup) {
  static std::map<std::string, std::string> made;
  auto& dir = made[setup.algo];
  if (dir.empty()) {
    dir = run_dir("reference_" + setup.algo);
    fs::remove_all(dir);
    run_to_end(train_args(setup, dir));
  }
  return dir;
}

// Where two files' bytes first differ, for the failure message (the weights are binary).
std::string difference(const std::string& expected, const std::string& actual) {
  std::size_t at = 0;
  while (at < expected.size() && at < actual.size() && expected[at] == actual[at]) ++at;
  return "differ from byte " + std::to_string(at) + " (sizes " + std::to_string(expected.size()) + " and " +
         std::to_string(actual.size()) + ")";
}

void expect_same_results(const std::string& expected, const std::string& actual) {
  for (const char* file : {"weights/slow.bin", "weights/fast.bin", "weights/gate.bin", "progress.csv", "episodes.csv",
                           "final_evaluation.txt"}) {
    ASSERT_TRUE(fs::exists(actual + "/" + file)) << file;
    const std::string want = read_file(expected + "/" + file), got = read_file(actual + "/" + file);
    EXPECT_TRUE(want == got) << file << ": " << difference(want, got);
  }
}

void resume_and_compare(const RunSetup& setup, const std::string& dir, const std::string& expect_in_log) {
  TrainProcess resumed({"--resume", dir});
  const int status = resumed.wait();
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << resumed.output();
  EXPECT_NE(resumed.output().find(expect_in_log), std::string::npos) << resumed.output();
  expect_same_results(reference(setup), dir);
}

std::string checkpoint_line(std::uint64_t step) { return "checkpoint at " + std::to_string(step) + " steps"; }
constexpr const char* kAnyCheckpoint = "checkpoint at ";

void kill_after_checkpoint_and_resume(const RunSetup& setup, const std::string& name) {
  const std::string dir = run_dir(name);
  fs::remove_all(dir);
  {
    TrainProcess run(train_args(setup, dir));
    ASSERT_TRUE(run.wait_for(kAnyCheckpoint, setup.kill_after_checkpoints)) << run.output();
    run.kill();  // somewhere in the episodes after that checkpoint
    const int status = run.wait();
    ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed:\n" << run.output();
  }
  resume_and_compare(setup, dir, "resume: from");
  fs::remove_all(dir);
}

TEST(TlaTrainResume, KilledInsideAnEpisode) { kill_after_checkpoint_and_resume(kTla, "episode"); }

TEST(TlaTrainResume, KilledInsideACheckpointWrite) {
  for (const char* stage : {"replay", "state"}) {
    const std::string dir = run_dir(std::string("write_") + stage);
    fs::remove_all(dir);
    std::vector<std::string> args = train_args(kTla, dir);
    args.insert(args.end(), {"--crash-at", "checkpoint:" + std::to_string(kTlaSecondCheckpoint) + ":" + stage});
    TrainProcess run(args);
    const int status = run.wait();
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << run.output();
    EXPECT_NE(run.output().find(kAnyCheckpoint), std::string::npos) << run.output();
    EXPECT_EQ(run.output().find(checkpoint_line(kTlaSecondCheckpoint)), std::string::npos) << run.output();
    // The checkpoint before it is the one the run goes on from.
    resume_and_compare(kTla, dir, "resume: from");
    fs::remove_all(dir);
  }
}

TEST(TlaTrainResume, KilledBeforeItsFirstCheckpoint) {
  const std::string dir = run_dir("first");
  fs::remove_all(dir);
  {
    TrainProcess run(train_args(kTla, dir));
    ASSERT_TRUE(run.wait_for("evaluation at 0 steps")) << run.output();
    run.kill();
    run.wait();
  }
  resume_and_compare(kTla, dir, "the run starts from the beginning");
  fs::remove_all(dir);
}

// The newest checkpoint damaged after the kill: the resume reports it, goes on from the one before,
// and still ends on the same bytes.
TEST(TlaTrainResume, ACorruptCheckpointIsSkippedForThePreviousOne) {
  const std::string dir = run_dir("corrupt");
  fs::remove_all(dir);
  {
    TrainProcess run(train_args(kTla, dir));
    ASSERT_TRUE(run.wait_for(checkpoint_line(kTlaSecondCheckpoint))) << run.output();
    run.kill();
    run.wait();
  }
  const std::string state = dir + "/resume/step_" + std::to_string(kTlaSecondCheckpoint) + "/state.bin";
  ASSERT_TRUE(fs::exists(state));
  fs::resize_file(state, fs::file_size(state) / 2);
  resume_and_compare(kTla, dir, "step_" + std::to_string(kTlaSecondCheckpoint) + " skipped: " + state);
  EXPECT_NE(read_file(dir + "/episodes.csv").size(), 0u);
  fs::remove_all(dir);
}

TEST(TlaTrainResume, TempoRlAndTheTabularAgentResumeToo) {
  const RunSetup temporl{"Pendulum-v1", "temporl", kTla.overrides, 2};
  kill_after_checkpoint_and_resume(temporl, "temporl");
  const RunSetup tabular{"Gridworld-Slalom", "tla_tabular", {"steps=6000", "eval_frequency=1000"}, 2};
  kill_after_checkpoint_and_resume(tabular, "tabular");
}

// The flags that name a run are the run directory's with --eval-only; giving one is a usage
// error (it used to be ignored), not an evaluation.
TEST(TlaTrainEvalOnly, FlagsTheRunDirectoryDecidesAreRefused) {
  for (const std::vector<std::string>& flag : {std::vector<std::string>{"--steps", "5"}, {"--env", "Hopper-v2"},
                                              {"--seed", "3"}, {"--run-dir", run_dir("other")}}) {
    std::vector<std::string> args = {"--eval-only", run_dir("eval_only_none")};
    args.insert(args.end(), flag.begin(), flag.end());
    TrainProcess run(args);
    const int status = run.wait();
    ASSERT_TRUE(WIFEXITED(status)) << flag[0];
    EXPECT_EQ(WEXITSTATUS(status), static_cast<int>(CLI::ExitCodes::ExcludesError)) << flag[0];
  }
}

// --weights evaluates a checkpoint and writes the table beside it; a gate held open or closed
// writes a file of its own. None of them replaces the evaluation of the run's final weights.
TEST(TlaTrainEvalOnly, EachEvaluationGoesToAFileOfItsOwn) {
  const std::string dir = run_dir("eval_files");
  fs::remove_all(dir);
  fs::copy(reference(kTla), dir, fs::copy_options::recursive);
  const std::string checkpoint = dir + "/checkpoints/step_" + std::to_string(kTlaSecondCheckpoint);
  run_to_end({"--eval-only", dir});
  const std::string final_table = read_file(dir + "/evaluation.txt");
  run_to_end({"--eval-only", dir, "--weights", checkpoint});
  run_to_end({"--eval-only", dir, "--weights", checkpoint, "--set", "eval_gate=open"});
  run_to_end({"--eval-only", dir, "--set", "eval_gate=closed"});
  EXPECT_EQ(read_file(dir + "/evaluation.txt"), final_table);
  const std::string label = "Pendulum-v1 tla seed 1, step_" + std::to_string(kTlaSecondCheckpoint);
  EXPECT_NE(read_file(checkpoint + "/evaluation.txt").find(label), std::string::npos);
  EXPECT_NE(read_file(checkpoint + "/evaluation_gate_open.txt").find(label + ", gate open"), std::string::npos);
  EXPECT_NE(read_file(dir + "/evaluation_gate_closed.txt").find("Pendulum-v1 tla seed 1, gate closed"),
            std::string::npos);
  // --weights belongs to --eval-only.
  TrainProcess training({"--env", "Pendulum-v1", "--weights", checkpoint});
  const int status = training.wait();
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), static_cast<int>(CLI::ExitCodes::RequiresError));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tla
