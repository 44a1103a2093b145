#include "tla_core/nn/network_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tla_core/common/error.h"
#include "tla_core/common/rng.h"

namespace tla {
namespace {

namespace fs = std::filesystem;

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() / ("tla_network_file_" + name)).string();
}

TEST(NetworkFile, ANetworkComesBackWithItsShapeOutputAndEveryParameter) {
  Rng rng(3);
  Mlp network({3, 5, 2}, OutputActivation::kTanh, 2.5f);
  network.init_uniform(rng);
  const std::string path = temp_path("round_trip.bin");
  save_network(network, path);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  const Mlp loaded = load_network(path);
  EXPECT_EQ(loaded.layer_sizes(), network.layer_sizes());
  EXPECT_EQ(loaded.output_activation(), OutputActivation::kTanh);
  EXPECT_EQ(loaded.output_scale(), 2.5f);
  EXPECT_EQ(loaded.parameters(), network.parameters());
  fs::remove(path);
}

TEST(NetworkFile, AMissingForeignOrTruncatedFileIsRejectedByName) {
  const std::string missing = temp_path("missing.bin");
  fs::remove(missing);
  try {
    load_network(missing);
    FAIL() << "a missing file loaded";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  const std::string foreign = temp_path("foreign.bin");
  std::ofstream(foreign) << "PK not a network\n";
  EXPECT_THROW(load_network(foreign), InvalidInput);

  Rng rng(4);
  Mlp network({2, 4, 1}, OutputActivation::kLinear, 1.0f);
  network.init_uniform(rng);
  const std::string truncated = temp_path("truncated.bin");
  save_network(network, truncated);
  fs::resize_file(truncated, fs::file_size(truncated) - 4);
  EXPECT_THROW(load_network(truncated), InvalidInput);
  fs::remove(foreign);
  fs::remove(truncated);
}

}  // namespace
}  // namespace tla
