#include "tla_core/run/run_state.h"

#include <gtest/gtest.h>

#include "tla_core/common/error.h"
#include "tla_core/run/components.h"

namespace tla {
namespace {

TrainConfig small_config() {
  return resolve_config("", {"env=Pendulum-v1", "steps=20", "eval_episodes=2", "hidden=8,8", "batch_size=4",
                             "start_steps=10", "replay_capacity=100"});
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// A state.bin of this config's run whose config.yaml text is `saved`, restored against the
// current config.yaml.
RunStateHeader restored(const std::string& saved) {
  const TrainConfig config = small_config();
  const auto learner = make_learner(config);
  const RunRecorder recorder(config.eval_episodes, config.return_range(), "");
  const std::string bytes = save_run_state(RunStateHeader{saved, 10, 1.5, "sim bytes"}, *learner, OpenEpisodes::kRefused, recorder);
  const auto fresh = make_learner(config);
  RunRecorder fresh_recorder(config.eval_episodes, config.return_range(), "");
  return restore_run_state(bytes, "state.bin", config.to_yaml(), *fresh, fresh_recorder);
}

TEST(RunState, ACheckpointOfTheSameConfigRestores) {
  const RunStateHeader header = restored(small_config().to_yaml());
  EXPECT_EQ(header.step, 10u);
  EXPECT_EQ(header.sim_state, "sim bytes");
}

// A checkpoint written before a key existed (here: as if `sync` were new) is of the same run
// while the key is at its default, so that adding a config key loses no run on disk.
TEST(RunState, ACheckpointFromBeforeAKeyExistedRestoresWhileTheKeyIsAtItsDefault) {
  const std::string without_sync = replaced(small_config().to_yaml(), "sync: true\n", "");
  EXPECT_EQ(restored(without_sync).step, 10u);
}

TEST(RunState, ACheckpointOfAnotherConfigIsRefusedNamingTheDifference) {
  try {
    restored(replaced(small_config().to_yaml(), "sync: true", "sync: false"));
    FAIL() << "restored a checkpoint of another configuration";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("sync: false"), std::string::npos) << e.what();
  }
  // A key the config no longer knows.
  EXPECT_THROW(restored(small_config().to_yaml() + "retired_key: 3\n"), InvalidInput);
}

}  // namespace
}  // namespace tla
