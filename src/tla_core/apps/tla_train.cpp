// tla_train: trains (or evaluates) one run in a single process with the components of the
// node graph. Example: tla_train --env Pendulum-v1 --algo tla --seed 0 --run-dir runs/pendulum
// Evaluation of a finished run: tla_train --eval-only runs/pendulum [--episodes 100]
// Each layer of a TLA run alone: tla_train --eval-only runs/pendulum --set eval_gate=open (or closed)
// A checkpoint: tla_train --eval-only runs/pendulum --weights runs/pendulum/checkpoints/step_10000
// A run that was stopped goes on from its newest checkpoint: tla_train --resume runs/pendulum
// Asynchronous mode: tla_train --env Pendulum-v1 --async --time-scale 10
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "tla_core/common/data_directory.h"
#include "tla_core/common/error.h"
#include "tla_core/common/process.h"
#include "tla_core/run/crash_point.h"
#include "tla_core/run/trainer.h"

namespace {

// Evaluates a finished run's final weights (or those of `weights`, a checkpoint's) with its own
// config: 0 training steps, one evaluation of `episodes` deterministic episodes on the run's
// evaluation env; the AUC column is the training curve's. The table goes beside the weights
// evaluated, and a gate held open or closed (--set eval_gate=) writes a file of its own, so no
// evaluation replaces another's.
int evaluate_run(const std::string& dir, const std::string& weights, int episodes, std::vector<std::string> overrides) {
  if (episodes > 0) overrides.push_back("eval_episodes=" + std::to_string(episodes));
  const tla::TrainConfig config = tla::resolve_config(dir + "/config.yaml", overrides);
  const tla::TrainResult result = tla::evaluate_saved_weights(dir, overrides, weights);
  const tla::EvaluationResult& eval = result.evaluations.back();
  const std::string label = config.env + " " + tla::to_string(config.algo) + " seed " + std::to_string(config.seed) +
                            (weights.empty() ? "" : ", " + std::filesystem::path(weights).filename().string()) +
                            tla::held_gate_label(config);
  const std::string table = tla::write_weights_evaluation(
      dir, eval, label, (weights.empty() ? dir : weights) + "/" + tla::weights_evaluation_file(config));
  std::cout << table;
  const double env_steps = eval.length * eval.episodes;
  std::printf("%.0f env steps in %.3f s (%.1f env steps/s)\n", env_steps, result.wall_seconds,
              env_steps / std::max(result.wall_seconds, 1e-9));
  return 0;
}

void print_result(const tla::TrainConfig& config, const tla::TrainResult& result, const std::string& run_dir) {
  if (!result.evaluations.empty()) {
    std::cout << "\nfinal evaluation:\n"
              << tla::format_table({config.env + " seed " + std::to_string(config.seed)}, {result.evaluations.back()});
  }
  std::cout << "wall time " << result.wall_seconds << " s, " << tla::format_step_time(result.learner, result.wall_seconds)
            << "; results in " << run_dir << std::endl;
}

}  // namespace

int main(int argc, char** argv) {
  tla::configure_process();
  CLI::App app{"Train a temporally layered (TLA) agent in one process."};
  std::string env = "Pendulum-v1";
  std::string algo = "tla";
  std::uint64_t seed = 0;
  std::string config_file;
  std::string config_dir = tla::data_directory("tla_ros", "config", TLA_CONFIG_DIR);
  std::string run_dir;
  std::uint64_t steps = 0;
  std::vector<std::string> overrides;
  std::string eval_only;
  std::string weights;
  std::string resume_dir;
  std::string crash_at;
  int episodes = 0;
  bool async_mode = false;
  std::string updates_per_step, control_rate, time_scale;  // the config keys' (checked there)
  app.add_option("--env", env, "environment name")->capture_default_str();
  app.add_option("--algo", algo, "algorithm: tla, td3, td3_ea, temporl; gridworlds: q, q_ea, tla_tabular")->capture_default_str();
  app.add_option("--seed", seed, "run seed")->capture_default_str();
  app.add_option("--steps", steps, "training steps (default: the env config's)");
  app.add_option("--config", config_file, "YAML config (default: <config-dir>/<env>.yaml)");
  app.add_option("--config-dir", config_dir, "directory of per-env YAML configs")->capture_default_str();
  app.add_option("--set", overrides, "override a config key: --set batch_size=128 (repeatable)");
  app.add_option("--run-dir", run_dir, "where to write config, progress.csv and weights (default: runs/<env>-<algo>-seed<seed>)");
  CLI::Option* eval_only_option = app.add_option(
      "--eval-only", eval_only, "evaluate the final weights of this run directory (its config; writes evaluation.txt there; with --set "
      "eval_gate=open or closed, TLA's fast or slow layer alone, evaluation_gate_<open|closed>.txt)");
  app.add_option("--resume", resume_dir,
                 "go on with the run in this directory (its config.yaml) from its newest whole checkpoint; a run "
                 "with none starts from the beginning")
      ->excludes("--env", "--algo", "--seed", "--steps", "--config", "--set", "--run-dir", "--eval-only");
  app.add_option("--crash-at", crash_at, "fault injection for tests: checkpoint:<step>:replay|state ends the process "
                                         "with SIGKILL inside that checkpoint's write");
  app.add_option("--weights", weights,
                 "with --eval-only: evaluate these weights ({slow,fast,gate}.bin, e.g. <run dir>/checkpoints/step_N) "
                 "instead of the run's final ones; the table is written beside them")
      ->needs(eval_only_option);
  app.add_option("--episodes", episodes, "with --eval-only: evaluation episodes (default: the run's eval_episodes)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--async", async_mode,
               "asynchronous mode, the same as --set sync=false: the learner on a thread of its own, training "
               "steps at a fixed rate (not deterministic; --resume goes on from its checkpoints, not as the run would have)")
      ->excludes("--resume", "--eval-only");
  app.add_option("--updates-per-step", updates_per_step,
                 "with --async: the learner's limit, updates per training step stored (--set updates_per_step=; "
                 "default 1)");
  app.add_option("--control-rate", control_rate,
                 "with --async: training steps per second of env time (--set control_rate=; default 0: the "
                 "env's own, 1/dt)");
  app.add_option("--time-scale", time_scale,
                 "with --async: env seconds per wall second (--set time_scale=; default 1)");
  // The run directory's config names the run; these flags would be ignored.
  eval_only_option->excludes("--env", "--algo", "--seed", "--steps", "--config", "--run-dir", "--crash-at",
                             "--updates-per-step", "--control-rate", "--time-scale");
  CLI11_PARSE(app, argc, argv);

  try {
    if (!eval_only.empty()) return evaluate_run(eval_only, weights, episodes, overrides);
    const auto log = [](const std::string& line) { std::cout << line << std::endl; };
    if (!resume_dir.empty()) {
      const tla::TrainConfig config = tla::resolve_config(resume_dir + "/config.yaml", {});
      std::cout << "tla_train: resuming " << resume_dir << " (" << config.env << " algo " << tla::to_string(config.algo) << " seed "
                << config.seed << ", " << config.steps << " steps)" << std::endl;
      tla::Trainer trainer(config, resume_dir);
      if (!crash_at.empty()) trainer.set_checkpoint_hook(tla::crash_point(crash_at));
      trainer.resume(log);
      const tla::TrainResult result = trainer.run(log);
      print_result(config, result, resume_dir);
      return 0;
    }
    const bool explicit_config = !config_file.empty();
    if (config_file.empty()) {
      const std::string candidate = config_dir + "/" + env + ".yaml";
      if (std::filesystem::exists(candidate)) config_file = candidate;
    }
    // Flags given on the command line override the config file; defaults do not (but the env's,
    // which names the config file when none is given).
    tla::RunArguments arguments;
    if (app.count("--env") || !explicit_config) arguments.env = env;
    if (app.count("--algo")) arguments.algo = algo;
    if (app.count("--seed")) arguments.seed = std::to_string(seed);
    if (app.count("--steps")) arguments.steps = std::to_string(steps);
    arguments.overrides = overrides;
    // The asynchronous mode's flags are its config keys' shorthands, applied after --set.
    if (async_mode) arguments.overrides.push_back("sync=false");
    if (!updates_per_step.empty()) arguments.overrides.push_back("updates_per_step=" + updates_per_step);
    if (!control_rate.empty()) arguments.overrides.push_back("control_rate=" + control_rate);
    if (!time_scale.empty()) arguments.overrides.push_back("time_scale=" + time_scale);
    const tla::TrainConfig config = tla::resolve_run_config(config_file, arguments);
    if (run_dir.empty()) run_dir = "runs/" + config.env + "-" + tla::to_string(config.algo) + "-seed" + std::to_string(config.seed);
    std::cout << "tla_train: " << config.env << " algo " << tla::to_string(config.algo) << " seed " << config.seed << ", "
              << config.steps << " steps, config " << (config_file.empty() ? "(defaults)" : config_file)
              << ", run dir " << run_dir << std::endl;
    tla::Trainer trainer(config, run_dir);
    if (!crash_at.empty()) trainer.set_checkpoint_hook(tla::crash_point(crash_at));
    const tla::TrainResult result = trainer.run(log);
    print_result(config, result, run_dir);
  } catch (const tla::InvalidInput& e) {
    std::cerr << "tla_train: " << e.what() << std::endl;
    return 2;
  }
  return 0;
}
