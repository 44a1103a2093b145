// Env steps per second of every MuJoCo env next to its ceiling: raw mj_step on the same model,
// frame_skip physics steps per env step, with nothing else. Both loops follow the same
// trajectory (same initial state, same constant action, episodes of the full 1000 steps
// whatever the termination rule says), so both pay for the same contacts. Prints the ratios.
//   rosrun tla_core env_benchmark [--benchmark_min_time=1]
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <cstdio>
#include <map>
#include <string>

#include "tla_core/common/process.h"
#include "tla_core/common/rng.h"
#include "tla_core/envs/mujoco_env.h"
#include "tla_core/envs/registry.h"

namespace {

const char* const kEnvs[] = {"InvertedPendulum-v2", "InvertedDoublePendulum-v2", "Hopper-v2",
                             "Walker2d-v2",         "HalfCheetah-v2",            "Ant-v2"};

tla::Vector random_action(const tla::Env& env, tla::Rng& rng) {
  tla::Vector a(env.action_spec().size());
  for (int i = 0; i < a.size(); ++i) a[i] = static_cast<float>(rng.uniform(env.action_spec().low[i], env.action_spec().high[i]));
  return a;
}

// The env's own step (validation, ctrl, physics, observation, reward, termination check).
void env_step(benchmark::State& state, const std::string& name) {
  auto env = tla::make_env(name);
  tla::Rng rng(1);
  env->reset(0);
  const tla::Vector action = random_action(*env, rng);
  int steps = 0;
  for (auto _ : state) {
    const tla::StepResult& r = env->step(action);
    benchmark::DoNotOptimize(r.reward);
    if (++steps == tla::MujocoEnv::kMaxSteps) {
      env->reset(0);
      steps = 0;
    }
  }
  state.SetItemsProcessed(state.iterations());
}

// The ceiling: mj_step frame_skip times on the env's own model and a fresh mjData.
void raw_mj_step(benchmark::State& state, const std::string& name) {
  auto env = tla::make_env(name);
  const auto& mujoco_env = dynamic_cast<const tla::MujocoEnv&>(*env);
  const mjModel* model = mujoco_env.model();
  env->reset(0);
  mjData* start = mj_copyData(nullptr, model, mujoco_env.data());  // the env's initial state
  mjData* data = mj_copyData(nullptr, model, start);
  tla::Rng rng(1);
  const tla::Vector action = random_action(*env, rng);
  int steps = 0;
  for (auto _ : state) {
    for (int i = 0; i < model->nu; ++i) data->ctrl[i] = action[i];
    for (int k = 0; k < mujoco_env.frame_skip(); ++k) mj_step(model, data);
    if (++steps == tla::MujocoEnv::kMaxSteps) {
      mj_copyData(data, model, start);
      steps = 0;
    }
  }
  mj_deleteData(data);
  mj_deleteData(start);
  state.SetItemsProcessed(state.iterations());
}

// Collects items/s per benchmark name to print the ratios after the console report.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.aggregate_name != "median") continue;
      const auto it = run.counters.find("items_per_second");
      if (it != run.counters.end()) rates_[run.run_name.function_name] = it->second.value;
    }
  }
  void print_ratios() const {
    std::printf("\n%-28s %14s %18s %8s\n", "env", "env steps/s", "mj_step/frame_skip", "ratio");
    for (const char* name : kEnvs) {
      const auto env = rates_.find(std::string("env_step/") + name);
      const auto raw = rates_.find(std::string("raw_mj_step/") + name);
      if (env == rates_.end() || raw == rates_.end()) continue;
      std::printf("%-28s %14.0f %18.0f %7.1f%%\n", name, env->second, raw->second, 100.0 * env->second / raw->second);
    }
  }

 private:
  std::map<std::string, double> rates_;
};

}  // namespace

int main(int argc, char** argv) {
  tla::configure_process();
  for (const char* name : kEnvs) {
    // Medians of 5 repetitions: this machine's speed varies from run to run.
    benchmark::RegisterBenchmark((std::string("raw_mj_step/") + name).c_str(), raw_mj_step, std::string(name))
        ->Repetitions(5)
        ->ReportAggregatesOnly(true);
    benchmark::RegisterBenchmark((std::string("env_step/") + name).c_str(), env_step, std::string(name))
        ->Repetitions(5)
        ->ReportAggregatesOnly(true);
  }
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_ratios();
  return 0;
}
