// The resolved configuration of a run: every key with its default, loaded from a YAML file,
// overridden by key=value pairs, and validated with errors that name the key and the value
// expected. The trainer CLI and every node resolve their configuration through this one class.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tla_core/envs/registry.h"
#include "tla_core/metrics/evaluation.h"
#include "tla_core/run/sim_driver.h"
#include "tla_core/tla/algorithm.h"
#include "tla_core/tla/learner_config.h"
#include "tla_core/tla/tabular_learner.h"

namespace tla {

struct TrainConfig {
  std::string env = "Pendulum-v1";
  Algorithm algo = Algorithm::kTla;  // parsed once, from its name (tla/algorithm.h)
  std::uint64_t seed = 0;
  std::uint64_t steps = 30000;
  std::uint64_t start_steps = 1000;
  std::uint64_t eval_frequency = 2500;
  int eval_episodes = 10;
  // Training steps between the checkpoints a run resumes from (run/checkpoint_schedule.h):
  // -1 at every evaluation (eval_frequency), 0 never.
  int checkpoint_every = -1;
  int slow_period = 6;
  double energy_penalty = 1.0;
  double consistency_penalty = 1.0;
  double exploration_noise = 0.1;
  double gate_epsilon = 0.1;
  int batch_size = 256;
  std::uint64_t replay_capacity = 1000000;
  double discount = 0.99;
  double polyak = 0.005;
  double policy_noise = 0.2;
  double noise_clip = 0.5;
  int policy_frequency = 2;
  double learning_rate = 3e-4;
  std::vector<int> hidden = {400, 300};
  std::string gate_target = "slow_critic";
  bool zero_slow_action_when_fast = false;
  bool zero_slow_action_in_gate = false;  // also in the gate's windows; needs the one above
  // The gate of the evaluation episodes (TLA): "learned" (its Q-network), "open" (the fast layer
  // acts at every step) or "closed" (the slow action is held for every window), to read what each
  // layer does alone. Training is the same whichever is set.
  std::string eval_gate = "learned";
  // false: the asynchronous mode (not deterministic): the learner runs apart from the actors,
  // at most updates_per_step updates per training step; the env steps at control_rate steps
  // per second of env time (0: the env's own, 1/dt), time_scale env seconds per wall second.
  bool sync = true;
  double updates_per_step = 1.0;
  double control_rate = 0.0;
  double time_scale = 1.0;
  // Several actor groups feeding one learner (the asynchronous mode only): group actor_group of
  // actor_groups runs with seed + actor_group; steps counts the training steps of all.
  int actor_groups = 1;
  int actor_group = 0;
  bool parallel_updates = true;  // each step's updates on two cores (same results)
  int decision_budget = -1;  // Decision-Bounded MDP: decisions per episode (-1: unbounded)
  double budget_penalty = 0.0;
  int max_repeat = 0;  // TempoRL's longest repetition J (0: slow_period)
  // TempoRL's repeat network's Adam step size: Adam's default, as both original TempoRL
  // implementations leave it (the TD3 networks keep learning_rate).
  double repeat_learning_rate = 1e-3;
  double tabular_learning_rate = 0.1;  // the tabular agents' alpha
  double tabular_epsilon = 0.1;        // the tabular agents' exploration (the gate's: gate_epsilon)
  // Ant-v2's contact forces: "real" (computed after each step) or "zero" (as Gym 0.21 on
  // mujoco-py 2.x returned them; envs/ant.h).
  std::string contact_forces = "real";
  // The env's return range for the normalised AUC (none if return_max <= return_min).
  double return_min = 0.0;
  double return_max = 0.0;

  // Sets one key from its text form; throws InvalidInput naming the key.
  void set(const std::string& key, const std::string& value);
  // "key=value" (also "key:=value").
  void apply_override(const std::string& assignment);
  // Applies every key of a YAML mapping; unknown keys are rejected.
  void load_yaml_file(const std::string& path);
  void load_yaml_text(const std::string& text);
  // Throws InvalidInput for values out of range (tau < 1, negative batch size...).
  void validate() const;
  std::string to_yaml() const;
  static std::vector<std::string> keys();

  // The asynchronous mode's steps per second of env time: control_rate, or the env's 1/dt.
  double steps_per_second(double env_dt) const;
  LearnerConfig learner_config(float max_action) const;
  TabularConfig tabular_config() const;
  RewardConfig reward_config(float max_action) const;
  ReturnRange return_range() const { return ReturnRange{return_min, return_max}; }
  // TempoRL's longest repetition; the gate network's outputs (2 for TLA's gate, J for TempoRL).
  int repeat_limit() const;
  int gate_choices() const;
  SimConfig sim_config() const;
  EnvOptions env_options() const { return EnvOptions{contact_forces == "zero"}; }
  // checkpoint_every resolved: training steps between checkpoints, 0 for none.
  std::uint64_t checkpoint_period() const;
};

// Config file + overrides, resolved and validated: the one way nodes and the CLI load a config.
TrainConfig resolve_config(const std::string& config_file, const std::vector<std::string>& overrides);
// A run's arguments beside its config file (tla_train's flags, train.launch's arguments), in the
// one order of precedence: the file, then each named argument given, then the free key=value
// overrides.
struct RunArguments {
  std::optional<std::string> env;
  std::optional<std::string> algo;
  std::optional<std::string> seed;
  std::optional<std::string> steps;
  std::vector<std::string> overrides;
};
TrainConfig resolve_run_config(const std::string& config_file, const RunArguments& arguments);
// The config of actor group `group` joining a learner whose resolved config is learner_yaml
// (TrainConfig::to_yaml): the learner's, with the group's index and seed + group. Throws
// InvalidInput naming what does not fit (a sync run, a group outside actor_groups).
TrainConfig group_config(const std::string& learner_yaml, int group);
// Splits "a=1 b=2" or "a=1;b=2" into assignments.
std::vector<std::string> split_overrides(const std::string& text);
// The key of one "key=value" (or "key:=value") assignment; throws InvalidInput when it has none.
std::string override_key(const std::string& assignment);

}  // namespace tla
