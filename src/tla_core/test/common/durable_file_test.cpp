#include "tla_core/common/durable_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "tla_core/common/error.h"

namespace tla {
namespace {

std::string temp_dir() {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("tla_durable_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

TEST(DurableFile, WritesReplacesAndLeavesNoTemporary) {
  const std::string dir = temp_dir();
  const std::string path = dir + "/state.bin";
  write_file_durably(path, std::string("first\0x", 7));
  EXPECT_EQ(read_file(path), std::string("first\0x", 7));
  write_file_durably(path, "second");
  EXPECT_EQ(read_file(path), "second");
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  std::filesystem::remove_all(dir);
}

TEST(DurableFile, ErrorsNameThePath) {
  try {
    write_file_durably("/nonexistent-dir/x/state.bin", "x");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x/state.bin"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_file("/nonexistent-dir/file"), InvalidInput);
}

TEST(DurableFile, Crc32IsZlibs) {
  EXPECT_EQ(crc32_of("123456789"), 0xCBF43926u);  // the standard check value
  EXPECT_EQ(crc32_of(""), 0u);
}

}  // namespace
}  // namespace tla
