#include "tla_core/common/data_directory.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace tla {
namespace {

namespace fs = std::filesystem;

class DataDirectory : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/tla_data_directory_XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    prefix_ = pattern;
    fs::create_directories(prefix_ / "lib" / "tla_ros");
  }
  void TearDown() override { fs::remove_all(prefix_); }
  fs::path prefix_;
};

TEST_F(DataDirectory, AnInstalledExecutableReadsItsInstallSpace) {
  fs::create_directories(prefix_ / "share" / "tla_core" / "models");
  // A node of another package finds tla_core's models in the same install space.
  EXPECT_EQ(data_directory_for((prefix_ / "lib" / "tla_ros" / "sim").string(), "tla_core", "models", "/src/models"),
            (prefix_ / "share" / "tla_core" / "models").string());
}

TEST_F(DataDirectory, WithoutTheInstalledDirectoryItReadsTheSourceTree) {
  // A devel space has share/<package> (catkin's cmake files) but no data in it.
  fs::create_directories(prefix_ / "share" / "tla_core" / "cmake");
  EXPECT_EQ(data_directory_for((prefix_ / "lib" / "tla_core" / "tla_train").string(), "tla_core", "models", "/src/models"),
            "/src/models");
}

TEST_F(DataDirectory, AnExecutableOutsideALibDirectoryReadsTheSourceTree) {
  // A campaign's snapshot of tla_train (<runs>/bin/<hash>/tla_train) beside a share directory.
  fs::create_directories(prefix_ / "bin" / "0123");
  fs::create_directories(prefix_ / "share" / "tla_core" / "models");
  EXPECT_EQ(data_directory_for((prefix_ / "bin" / "0123" / "tla_train").string(), "tla_core", "models", "/src/models"),
            "/src/models");
}

TEST_F(DataDirectory, AFileWhereTheDirectoryShouldBeIsNotIt) {
  fs::create_directories(prefix_ / "share" / "tla_ros");
  std::FILE* file = std::fopen((prefix_ / "share" / "tla_ros" / "config").c_str(), "w");
  ASSERT_NE(file, nullptr);
  std::fclose(file);
  EXPECT_EQ(data_directory_for((prefix_ / "lib" / "tla_ros" / "x").string(), "tla_ros", "config", "/src/config"),
            "/src/config");
}

TEST(DataDirectoryOfThisProcess, ReadsTheLayoutOfItsOwnExecutable) {
  // This test runs from <devel>/lib/tla_core, where catkin keeps <devel>/share/tla_core/cmake.
  const fs::path executable = fs::read_symlink("/proc/self/exe");
  const fs::path devel_share = executable.parent_path().parent_path().parent_path() / "share" / "tla_core";
  ASSERT_TRUE(fs::is_directory(devel_share / "cmake")) << devel_share;
  EXPECT_EQ(data_directory("tla_core", "cmake", "/src/cmake"), (devel_share / "cmake").string());
  EXPECT_EQ(data_directory("tla_core", "models", "/src/models"), "/src/models");
}

}  // namespace
}  // namespace tla
