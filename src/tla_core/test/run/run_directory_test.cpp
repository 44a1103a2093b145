#include "tla_core/run/run_directory.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "tla_core/common/durable_file.h"
#include "tla_core/common/error.h"

namespace tla {
namespace {

namespace fs = std::filesystem;

std::string temp_dir(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("tla_run_directory_" + name);
  fs::remove_all(dir);
  return dir.string();
}

std::string rest_of(std::ifstream& in) { return {std::istreambuf_iterator<char>(in), {}}; }

// A reader that opened the old file still reads all of it: the new file replaced the old one
// rather than being written over it, so a kill mid-write cannot leave half of either.
TEST(RunDirectory, ConfigIsReplacedWhole) {
  const std::string path = temp_dir("config");
  const RunDirectory dir(path);
  dir.write_config("env: Pendulum-v1\nsteps: 20\n");
  std::ifstream old_reader(path + "/config.yaml");
  dir.write_config("env: Hopper-v2\n");
  EXPECT_EQ(rest_of(old_reader), "env: Pendulum-v1\nsteps: 20\n");
  EXPECT_EQ(read_file(path + "/config.yaml"), "env: Hopper-v2\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(path), fs::directory_iterator()), 1) << "a temporary left behind";
  fs::remove_all(path);
}

TEST(RunDirectory, TextIsReplacedWhole) {
  const std::string path = temp_dir("text");
  const RunDirectory dir(path);
  dir.write_text("final_evaluation.txt", "first table\n");
  std::ifstream old_reader(path + "/final_evaluation.txt");
  dir.write_text("final_evaluation.txt", "second table\n");
  EXPECT_EQ(rest_of(old_reader), "first table\n");
  EXPECT_EQ(read_file(path + "/final_evaluation.txt"), "second table\n");
  fs::remove_all(path);
}

TEST(RunDirectory, AConfigThatCannotBeWrittenIsAnErrorNamingIt) {
  const std::string path = temp_dir("unwritable");
  const RunDirectory dir(path);
  fs::create_directories(path + "/config.yaml/inside");  // a directory where the file should go
  try {
    dir.write_config("steps: 20\n");
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find(path + "/config.yaml"), std::string::npos) << e.what();
  }
  fs::remove_all(path);
}

}  // namespace
}  // namespace tla
