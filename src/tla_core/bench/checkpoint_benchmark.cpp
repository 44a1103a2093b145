// What a checkpoint costs for a long MuJoCo run: Hopper-v2's TLA learner with 500,000 transitions
// in its buffers (half its 1M-step run), written as the run writes it. Prints the machine, the
// size of state.bin and of the replay segments, the time of the first write (every transition),
// of the next one (the 5,000 transitions of one evaluation period, incremental), and of loading
// the newest checkpoint back into a new learner. The times include flushing to the disk.
//   rosrun tla_core checkpoint_benchmark [--transitions N] [--dir DIR]
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "tla_core/common/data_directory.h"
#include "tla_core/common/rng.h"
#include "tla_core/envs/registry.h"
#include "tla_core/run/checkpoint_store.h"
#include "tla_core/run/components.h"
#include "tla_core/run/run_recorder.h"
#include "tla_core/run/run_state.h"

namespace {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown CPU";
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

std::uint64_t bytes_under(const std::string& dir) {
  std::uint64_t total = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) total += entry.file_size();
  }
  return total;
}

// Feeds whole episodes of random steps (episode length 1000, Hopper's limit) to the learner.
void add_transitions(tla::Learner& learner, std::uint64_t& total_step, std::uint64_t& episode, std::uint64_t count,
                     int state_dim, int action_dim, tla::Rng& rng) {
  const std::uint64_t end = total_step + count;
  while (total_step < end) {
    for (int step = 0; step < 1000 && total_step < end; ++step, ++total_step) {
      tla::StepRecord r;
      r.episode = episode;
      r.step = step;
      r.total_step = total_step;
      r.window_start = step % 9 == 0;
      r.state = tla::Vector::NullaryExpr(state_dim, [&] { return static_cast<float>(rng.normal()); });
      r.next_state = tla::Vector::NullaryExpr(state_dim, [&] { return static_cast<float>(rng.normal()); });
      r.slow_action = tla::Vector::Constant(action_dim, 0.1f);
      r.gate = step % 27 < 9;
      if (r.gate) r.fast_action = tla::Vector::Constant(action_dim, 0.2f);
      r.action = r.gate ? r.fast_action : r.slow_action;
      r.reward = rng.uniform();
      r.truncated = step == 999 || total_step + 1 == end;
      learner.observe(r);
    }
    ++episode;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Checkpoint size and write time of Hopper-v2's TLA learner at 500k transitions."};
  std::uint64_t transitions = 500000;
  std::string dir = (std::filesystem::temp_directory_path() / "tla_checkpoint_benchmark").string();
  app.add_option("--transitions", transitions, "transitions in the buffers at the first checkpoint")->capture_default_str();
  app.add_option("--dir", dir, "run directory to write the checkpoints into (removed first)")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  std::printf("machine: %s, %u hardware threads, OPENBLAS_CORETYPE=%s\n", cpu_model().c_str(),
              std::thread::hardware_concurrency(), std::getenv("OPENBLAS_CORETYPE") ? std::getenv("OPENBLAS_CORETYPE") : "-");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  // Hopper's TLA config, with learning held off: only the buffers and the networks matter here.
  const tla::TrainConfig config = tla::resolve_config(tla::data_directory("tla_ros", "config", TLA_CONFIG_DIR) + "/Hopper-v2.yaml", {"start_steps=100000000"});
  const auto env = tla::make_env(config.env);
  const int state_dim = env->observation_spec().size(), action_dim = env->action_spec().size();
  auto learner = tla::make_learner(config);
  tla::RunRecorder recorder(config.eval_episodes, config.return_range(), "");
  tla::Rng rng(1);
  std::uint64_t total_step = 0, episode = 0;
  add_transitions(*learner, total_step, episode, transitions, state_dim, action_dim, rng);
  const tla::StoredTransitions held = learner->stored();
  std::printf("buffers: slow %zu, fast %zu, gate %zu transitions (state %d, action %d values)\n", held.slow, held.fast,
              held.gate, state_dim, action_dim);

  tla::CheckpointStore store(dir);
  const auto write = [&](const char* what) {
    const auto started = std::chrono::steady_clock::now();
    const std::string state =
        tla::save_run_state(tla::RunStateHeader{config.to_yaml(), total_step, 0.0, "sim"}, *learner,
                            tla::OpenEpisodes::kRefused, recorder);
    store.write(total_step, state, learner->replay());
    const double took = seconds_since(started);
    std::printf("%-44s %8.3f s   state.bin %6.1f MB   resume/ now %7.1f MB\n", what, took,
                static_cast<double>(state.size()) / 1e6, static_cast<double>(bytes_under(dir + "/resume")) / 1e6);
  };
  write("first checkpoint (every transition):");
  add_transitions(*learner, total_step, episode, 5000, state_dim, action_dim, rng);
  write("next checkpoint (5,000 new transitions):");

  const auto started = std::chrono::steady_clock::now();
  tla::CheckpointStore reader(dir);
  const auto checkpoint = reader.load_latest([](const std::string& line) { std::printf("%s\n", line.c_str()); });
  auto restored = tla::make_learner(config);
  tla::RunRecorder restored_recorder(config.eval_episodes, config.return_range(), "");
  tla::restore_run_state(checkpoint->state, "state.bin", config.to_yaml(), *restored, restored_recorder);
  reader.restore_replay(*checkpoint, restored->replay());
  std::printf("%-44s %8.3f s   (%zu fast transitions back)\n", "load and restore the newest:", seconds_since(started),
              restored->stored().fast);
  std::filesystem::remove_all(dir);
  return 0;
}
