// tla_train: trains (or evaluates) one run in a single process with the components of the
// node graph. Example: tla_train --env Pendulum-v1 --algo tla --seed 0 --run-dir runs/pendulum
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "tla_core/common/error.h"
#include "tla_core/common/process.h"
#include "tla_core/run/trainer.h"

int main(int argc, char** argv) {
  tla::configure_process();
  CLI::App app{"Train a temporally layered (TLA) agent in one process."};
  std::string env = "Pendulum-v1";
  std::string algo = "tla";
  std::uint64_t seed = 0;
  std::string config_file;
  std::string config_dir = TLA_CONFIG_DIR;
  std::string run_dir;
  std::uint64_t steps = 0;
  std::vector<std::string> overrides;
  app.add_option("--env", env, "environment name")->capture_default_str();
  app.add_option("--algo", algo, "algorithm: tla, td3, td3_ea, temporl; gridworlds: q, q_ea, tla_tabular")->capture_default_str();
  app.add_option("--seed", seed, "run seed")->capture_default_str();
  app.add_option("--steps", steps, "training steps (default: the env config's)");
  app.add_option("--config", config_file, "YAML config (default: <config-dir>/<env>.yaml)");
  app.add_option("--config-dir", config_dir, "directory of per-env YAML configs")->capture_default_str();
  app.add_option("--set", overrides, "override a config key: --set batch_size=128 (repeatable)");
  app.add_option("--run-dir", run_dir, "where to write config, progress.csv and weights (default: runs/<env>-<algo>-seed<seed>)");
  CLI11_PARSE(app, argc, argv);

  try {
    const bool explicit_config = !config_file.empty();
    if (config_file.empty()) {
      const std::string candidate = config_dir + "/" + env + ".yaml";
      if (std::filesystem::exists(candidate)) config_file = candidate;
    }
    // Flags given on the command line override the config file; defaults do not.
    std::vector<std::string> all;
    if (app.count("--env") || !explicit_config) all.push_back("env=" + env);
    if (app.count("--algo")) all.push_back("algo=" + algo);
    if (app.count("--seed")) all.push_back("seed=" + std::to_string(seed));
    if (steps > 0) all.push_back("steps=" + std::to_string(steps));
    all.insert(all.end(), overrides.begin(), overrides.end());
    const tla::TrainConfig config = tla::resolve_config(config_file, all);
    if (run_dir.empty()) run_dir = "runs/" + config.env + "-" + config.algo + "-seed" + std::to_string(config.seed);
    std::cout << "tla_train: " << config.env << " algo " << config.algo << " seed " << config.seed << ", "
              << config.steps << " steps, config " << (config_file.empty() ? "(defaults)" : config_file)
              << ", run dir " << run_dir << std::endl;
    tla::Trainer trainer(config, run_dir);
    const tla::TrainResult result = trainer.run([](const std::string& line) { std::cout << line << std::endl; });
    if (!result.evaluations.empty()) {
      std::cout << "\nfinal evaluation:\n"
                << tla::format_table({config.env + " seed " + std::to_string(config.seed)}, {result.evaluations.back()});
    }
    std::cout << "wall time " << result.wall_seconds << " s, "
              << 1000.0 * result.wall_seconds / static_cast<double>(std::max<std::uint64_t>(config.steps, 1))
              << " ms per training step; results in " << run_dir << std::endl;
  } catch (const tla::InvalidInput& e) {
    std::cerr << "tla_train: " << e.what() << std::endl;
    return 2;
  }
  return 0;
}
