#include "tla_core/common/data_directory.h"

#include <gtest/gtest.h>

#include <cstdio>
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
    fs::create_directories(prefix_ / "lib");
  }
  void TearDown() override { fs::remove_all(prefix_); }
  std::string library() const { return (prefix_ / "lib" / "libtla_core.so").string(); }
  fs::path prefix_;
};

TEST_F(DataDirectory, AnInstalledLibraryReadsItsInstallSpace) {
  fs::create_directories(prefix_ / "share" / "tla_core" / "models");
  fs::create_directories(prefix_ / "share" / "tla_ros" / "config");
  EXPECT_EQ(data_directory_for(library(), "tla_core", "models", "/src/models"),
            (prefix_ / "share" / "tla_core" / "models").string());
  EXPECT_EQ(data_directory_for(library(), "tla_ros", "config", "/src/config"),
            (prefix_ / "share" / "tla_ros" / "config").string());
}

TEST_F(DataDirectory, WithoutTheInstalledDirectoryItReadsTheSourceTree) {
  // A devel space has share/<package> (catkin's cmake files) but no data in it.
  fs::create_directories(prefix_ / "share" / "tla_core" / "cmake");
  EXPECT_EQ(data_directory_for(library(), "tla_core", "models", "/src/models"), "/src/models");
}

TEST_F(DataDirectory, ALibraryOutsideALibDirectoryReadsTheSourceTree) {
  // A campaign's snapshot of tla_train and its library (<runs>/bin/<hash>/) beside a share directory.
  fs::create_directories(prefix_ / "bin" / "0123");
  fs::create_directories(prefix_ / "bin" / "share" / "tla_core" / "models");
  fs::create_directories(prefix_ / "share" / "tla_core" / "models");
  EXPECT_EQ(data_directory_for((prefix_ / "bin" / "0123" / "libtla_core.so").string(), "tla_core", "models",
                               "/src/models"),
            "/src/models");
}

TEST_F(DataDirectory, AFileWhereTheDirectoryShouldBeIsNotIt) {
  fs::create_directories(prefix_ / "share" / "tla_ros");
  std::FILE* file = std::fopen((prefix_ / "share" / "tla_ros" / "config").c_str(), "w");
  ASSERT_NE(file, nullptr);
  std::fclose(file);
  EXPECT_EQ(data_directory_for(library(), "tla_ros", "config", "/src/config"), "/src/config");
}

TEST(DataDirectoryOfThisProcess, ReadsTheLayoutOfTheLibraryItLoaded) {
  // This test runs from <devel>/lib/tla_core and loads <devel>/lib/libtla_core.so; catkin keeps
  // <devel>/share/tla_core/cmake.
  const fs::path executable = fs::read_symlink("/proc/self/exe");
  const fs::path devel_share = executable.parent_path().parent_path().parent_path() / "share" / "tla_core";
  ASSERT_TRUE(fs::is_directory(devel_share / "cmake")) << devel_share;
  EXPECT_EQ(data_directory("tla_core", "cmake", "/src/cmake"), fs::canonical(devel_share / "cmake").string());
  EXPECT_EQ(data_directory("tla_core", "models", "/src/models"), "/src/models");
}

}  // namespace
}  // namespace tla
