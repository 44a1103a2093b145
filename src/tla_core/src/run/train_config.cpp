#include "tla_core/run/train_config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>
#include <utility>

#include "tla_core/common/error.h"
#include "tla_core/envs/registry.h"
#include "tla_core/tla/learner.h"

namespace tla {
namespace {

std::uint64_t parse_count(const std::string& key, const std::string& value) {
  std::size_t used = 0;
  long long parsed = 0;
  try {
    parsed = std::stoll(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != value.size() || value.empty()) {
    throw InvalidInput(key + ": expected a non-negative integer, got '" + value + "'");
  }
  if (parsed < 0) throw InvalidInput(key + ": expected a non-negative integer, got " + value);
  return static_cast<std::uint64_t>(parsed);
}

int parse_int(const std::string& key, const std::string& value) {
  std::size_t used = 0;
  int parsed = 0;
  try {
    parsed = std::stoi(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != value.size() || value.empty()) throw InvalidInput(key + ": expected an integer, got '" + value + "'");
  return parsed;
}

double parse_real(const std::string& key, const std::string& value) {
  std::size_t used = 0;
  double parsed = 0;
  try {
    parsed = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != value.size() || value.empty() || !std::isfinite(parsed)) {
    throw InvalidInput(key + ": expected a finite number, got '" + value + "'");
  }
  return parsed;
}

bool parse_bool(const std::string& key, const std::string& value) {
  if (value == "true" || value == "1" || value == "True") return true;
  if (value == "false" || value == "0" || value == "False") return false;
  throw InvalidInput(key + ": expected true or false, got '" + value + "'");
}

std::vector<int> parse_sizes(const std::string& key, const std::string& value) {
  std::vector<int> sizes;
  std::string text = value;
  for (char& c : text) {
    if (c == '[' || c == ']' || c == ',') c = ' ';
  }
  std::istringstream in(text);
  std::string item;
  while (in >> item) sizes.push_back(parse_int(key, item));
  if (sizes.empty()) throw InvalidInput(key + ": expected a list of layer sizes like [400, 300], got '" + value + "'");
  return sizes;
}

std::string join_sizes(const std::vector<int>& sizes) {
  std::string out = "[";
  for (std::size_t i = 0; i < sizes.size(); ++i) out += (i ? ", " : "") + std::to_string(sizes[i]);
  return out + "]";
}

using Setter = std::function<void(TrainConfig&, const std::string&, const std::string&)>;
using Getter = std::function<std::string(const TrainConfig&)>;
struct Field {
  Setter set;
  Getter get;
};

std::string real_text(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

#define TLA_COUNT(name) {#name, {[](TrainConfig& c, const std::string& k, const std::string& v) { c.name = parse_count(k, v); }, [](const TrainConfig& c) { return std::to_string(c.name); }}}
#define TLA_INT(name) {#name, {[](TrainConfig& c, const std::string& k, const std::string& v) { c.name = parse_int(k, v); }, [](const TrainConfig& c) { return std::to_string(c.name); }}}
#define TLA_REAL(name) {#name, {[](TrainConfig& c, const std::string& k, const std::string& v) { c.name = parse_real(k, v); }, [](const TrainConfig& c) { return real_text(c.name); }}}
#define TLA_BOOL(name) {#name, {[](TrainConfig& c, const std::string& k, const std::string& v) { c.name = parse_bool(k, v); }, [](const TrainConfig& c) { return std::string(c.name ? "true" : "false"); }}}
#define TLA_TEXT(name) {#name, {[](TrainConfig& c, const std::string&, const std::string& v) { c.name = v; }, [](const TrainConfig& c) { return c.name; }}}

const std::map<std::string, Field>& fields() {
  static const std::map<std::string, Field> table = {
      TLA_TEXT(env), TLA_COUNT(seed), TLA_COUNT(steps), TLA_COUNT(start_steps),
      TLA_COUNT(eval_frequency), TLA_INT(eval_episodes), TLA_INT(checkpoint_every), TLA_INT(slow_period), TLA_REAL(energy_penalty),
      TLA_REAL(consistency_penalty), TLA_REAL(exploration_noise), TLA_REAL(gate_epsilon), TLA_INT(batch_size),
      TLA_COUNT(replay_capacity), TLA_REAL(discount), TLA_REAL(polyak), TLA_REAL(policy_noise),
      TLA_REAL(noise_clip), TLA_INT(policy_frequency), TLA_REAL(learning_rate), TLA_TEXT(gate_target), TLA_TEXT(contact_forces), TLA_TEXT(eval_gate),
      TLA_BOOL(zero_slow_action_when_fast),
      TLA_BOOL(zero_slow_action_in_gate), TLA_BOOL(sync), TLA_REAL(updates_per_step), TLA_REAL(control_rate), TLA_REAL(time_scale), TLA_INT(actor_groups), TLA_INT(actor_group),
      TLA_INT(decision_budget), TLA_REAL(budget_penalty), TLA_BOOL(parallel_updates), TLA_INT(max_repeat), TLA_REAL(repeat_learning_rate),
      TLA_REAL(tabular_learning_rate), TLA_REAL(tabular_epsilon), TLA_REAL(return_min), TLA_REAL(return_max),
      {"algo", {[](TrainConfig& c, const std::string&, const std::string& v) { c.algo = algorithm_from_string(v); },
                [](const TrainConfig& c) { return to_string(c.algo); }}},
      {"hidden", {[](TrainConfig& c, const std::string& k, const std::string& v) { c.hidden = parse_sizes(k, v); },
                  [](const TrainConfig& c) { return join_sizes(c.hidden); }}},
  };
  return table;
}

#undef TLA_COUNT
#undef TLA_INT
#undef TLA_REAL
#undef TLA_BOOL
#undef TLA_TEXT

std::string scalar_text(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  if (node.IsSequence()) {
    std::string out;
    for (const auto& item : node) out += (out.empty() ? "" : ",") + item.as<std::string>();
    return out;
  }
  return "";
}

void apply_yaml(TrainConfig& config, const YAML::Node& root, const std::string& origin) {
  if (!root || root.IsNull()) return;
  if (!root.IsMap()) throw InvalidInput(origin + ": expected a mapping of key: value");
  for (const auto& item : root) {
    const std::string key = item.first.as<std::string>();
    config.set(key, scalar_text(item.second));
  }
}

}  // namespace

std::vector<std::string> TrainConfig::keys() {
  std::vector<std::string> names;
  for (const auto& entry : fields()) names.push_back(entry.first);
  return names;
}

void TrainConfig::set(const std::string& key, const std::string& value) {
  const auto it = fields().find(key);
  if (it == fields().end()) {
    std::string list;
    for (const auto& name : keys()) list += (list.empty() ? "" : ", ") + name;
    throw InvalidInput("config key '" + key + "' is unknown; known keys: " + list);
  }
  it->second.set(*this, key, value);
}

namespace {

// Where an assignment's key ends and where its value starts ("key:=value" before "key=value").
std::pair<std::size_t, std::size_t> split_assignment(const std::string& assignment) {
  std::size_t eq = assignment.find(":=");
  std::size_t value_at = eq + 2;
  if (eq == std::string::npos) {
    eq = assignment.find('=');
    value_at = eq + 1;
  }
  if (eq == std::string::npos || eq == 0) {
    throw InvalidInput("override '" + assignment + "': expected key=value");
  }
  return {eq, value_at};
}

}  // namespace

std::string override_key(const std::string& assignment) {
  return assignment.substr(0, split_assignment(assignment).first);
}

void TrainConfig::apply_override(const std::string& assignment) {
  const auto [key_end, value_at] = split_assignment(assignment);
  set(assignment.substr(0, key_end), assignment.substr(value_at));
}

void TrainConfig::load_yaml_text(const std::string& text) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InvalidInput(std::string("config: not valid YAML: ") + e.what());
  }
  apply_yaml(*this, root, "config");
}

void TrainConfig::load_yaml_file(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InvalidInput("config_file: cannot read '" + path + "'");
  } catch (const YAML::Exception& e) {
    throw InvalidInput("config_file '" + path + "': not valid YAML: " + e.what());
  }
  apply_yaml(*this, root, path);
}

void TrainConfig::validate() const {
  const auto task = make_env(env);  // throws with the list of known envs
  const bool tabular = is_tabular(algo);
  if (task->discrete_actions() > 0 && !tabular) {
    throw InvalidInput("algo: '" + to_string(algo) + "' expects a continuous action space, but env '" + env + "' has " +
                       std::to_string(task->discrete_actions()) + " discrete actions; expected q, q_ea or tla_tabular");
  }
  if (tabular && task->discrete_states() == 0) {
    throw InvalidInput("algo: '" + to_string(algo) + "' is tabular and needs a gridworld, but env '" + env +
                       "' has continuous states; expected tla, td3, td3_ea or temporl");
  }
  const auto require = [](bool ok, const std::string& message) {
    if (!ok) throw InvalidInput(message);
  };
  require(slow_period >= 1, "slow_period: expected an integer >= 1, got " + std::to_string(slow_period));
  require(max_repeat >= 0 && max_repeat != 1,
          "max_repeat: expected 0 (slow_period) or an integer >= 2, got " + std::to_string(max_repeat));
  require(algo != Algorithm::kTempoRl || repeat_limit() >= 2,
          "slow_period: expected >= 2 for temporl (its longest repetition, unless max_repeat is set), got " +
              std::to_string(slow_period));
  require(decision_budget >= -1 && decision_budget != 0,
          "decision_budget: expected -1 (unbounded) or an integer >= 1, got " + std::to_string(decision_budget));
  require(budget_penalty <= 0, "budget_penalty: expected <= 0, got " + real_text(budget_penalty));
  require(batch_size >= 1, "batch_size: expected an integer >= 1, got " + std::to_string(batch_size));
  require(checkpoint_every >= -1,
          "checkpoint_every: expected -1 (every evaluation), 0 (never) or a step count, got " +
              std::to_string(checkpoint_every));
  require(eval_episodes >= 1, "eval_episodes: expected an integer >= 1, got " + std::to_string(eval_episodes));
  require(replay_capacity >= 1, "replay_capacity: expected >= 1, got 0");
  require(policy_frequency >= 1, "policy_frequency: expected an integer >= 1, got " + std::to_string(policy_frequency));
  require(energy_penalty >= 0, "energy_penalty: expected >= 0, got " + real_text(energy_penalty));
  require(consistency_penalty >= 0, "consistency_penalty: expected >= 0, got " + real_text(consistency_penalty));
  require(exploration_noise >= 0, "exploration_noise: expected >= 0, got " + real_text(exploration_noise));
  require(gate_epsilon >= 0 && gate_epsilon <= 1, "gate_epsilon: expected a probability in [0, 1], got " + real_text(gate_epsilon));
  require(discount >= 0 && discount <= 1, "discount: expected a number in [0, 1], got " + real_text(discount));
  require(polyak > 0 && polyak <= 1, "polyak: expected a number in (0, 1], got " + real_text(polyak));
  require(learning_rate > 0, "learning_rate: expected > 0, got " + real_text(learning_rate));
  require(repeat_learning_rate > 0, "repeat_learning_rate: expected > 0, got " + real_text(repeat_learning_rate));
  require(policy_noise >= 0, "policy_noise: expected >= 0, got " + real_text(policy_noise));
  require(noise_clip >= 0, "noise_clip: expected >= 0, got " + real_text(noise_clip));
  require(return_max >= return_min, "return_max: expected >= return_min (" + real_text(return_min) + "), got " +
                                        real_text(return_max));
  require(tabular_learning_rate > 0 && tabular_learning_rate <= 1,
          "tabular_learning_rate: expected a number in (0, 1], got " + real_text(tabular_learning_rate));
  require(tabular_epsilon >= 0 && tabular_epsilon <= 1,
          "tabular_epsilon: expected a probability in [0, 1], got " + real_text(tabular_epsilon));
  for (const int size : hidden) require(size >= 1, "hidden: expected layer sizes >= 1, got " + std::to_string(size));
  require(std::isfinite(updates_per_step) && updates_per_step > 0,
          "updates_per_step: expected a number > 0, got " + real_text(updates_per_step));
  require(std::isfinite(control_rate) && control_rate >= 0,
          "control_rate: expected a number >= 0 (0: the env's 1/dt), got " + real_text(control_rate));
  require(std::isfinite(time_scale) && time_scale > 0, "time_scale: expected a number > 0, got " + real_text(time_scale));
  require(sync || !tabular, kNoAsyncMode);
  require(actor_groups >= 1, "actor_groups: expected an integer >= 1, got " + std::to_string(actor_groups));
  require(actor_groups == 1 || !sync,
          "actor_groups: several actor groups run in the asynchronous mode only; expected 1 with sync=true, got " +
              std::to_string(actor_groups));
  require(actor_group >= 0 && actor_group < actor_groups,
          "actor_group: expected 0.." + std::to_string(actor_groups - 1) + ", got " + std::to_string(actor_group));
  require(zero_slow_action_when_fast || !zero_slow_action_in_gate,
          "zero_slow_action_in_gate: expected false unless zero_slow_action_when_fast is true");
  gate_target_from_string(gate_target);
  require(contact_forces == "real" || contact_forces == "zero",
          "contact_forces: expected real or zero, got '" + contact_forces + "'");
  require(eval_gate == "learned" || eval_gate == "open" || eval_gate == "closed",
          "eval_gate: expected learned, open or closed, got '" + eval_gate + "'");
  require(eval_gate == "learned" || algo == Algorithm::kTla || algo == Algorithm::kTlaTabular,
          "eval_gate: expected learned for algo " + to_string(algo) + " (open and closed are TLA's gate)");
}

double TrainConfig::steps_per_second(double env_dt) const { return control_rate > 0 ? control_rate : 1.0 / env_dt; }

std::uint64_t TrainConfig::checkpoint_period() const {
  return checkpoint_every < 0 ? eval_frequency : static_cast<std::uint64_t>(checkpoint_every);
}

std::string TrainConfig::to_yaml() const {
  std::string out;
  for (const auto& entry : fields()) out += entry.first + ": " + entry.second.get(*this) + "\n";
  return out;
}

RewardConfig TrainConfig::reward_config(float max_action) const {
  const Algorithm algorithm = algo;
  RewardConfig c;
  // The decision penalties belong to TLA's gate: the other algorithms learn from the env reward alone.
  const bool penalised = layers_of(algorithm).gate && !gate_chooses_repeat(algorithm);
  c.slow_period = window_period(algorithm, slow_period);
  c.energy_penalty = penalised ? energy_penalty : 0.0;
  c.consistency_penalty = penalised ? consistency_penalty : 0.0;
  c.max_action = max_action;
  c.zero_slow_action_when_fast = zero_slow_action_when_fast;
  c.zero_slow_action_in_gate = zero_slow_action_in_gate;
  return c;
}

TabularConfig TrainConfig::tabular_config() const {
  TabularConfig c;
  c.layers = layers_of(algo);
  c.rewards = reward_config(1.0f);
  c.learning_rate = static_cast<float>(tabular_learning_rate);
  c.discount = static_cast<float>(discount);
  c.start_steps = start_steps;
  return c;
}

int TrainConfig::repeat_limit() const { return max_repeat > 0 ? max_repeat : slow_period; }

int TrainConfig::gate_choices() const {
  return gate_chooses_repeat(algo) ? repeat_limit() : 2;
}

LearnerConfig TrainConfig::learner_config(float max_action) const {
  LearnerConfig c;
  const Algorithm algorithm = algo;
  c.layers = layers_of(algorithm);
  c.td3.hidden = hidden;
  c.td3.learning_rate = static_cast<float>(learning_rate);
  c.td3.discount = static_cast<float>(discount);
  c.td3.polyak = static_cast<float>(polyak);
  c.td3.policy_noise = static_cast<float>(policy_noise);
  c.td3.noise_clip = static_cast<float>(noise_clip);
  c.td3.policy_frequency = policy_frequency;
  c.gate.hidden = hidden;
  c.gate.learning_rate = static_cast<float>(gate_chooses_repeat(algorithm) ? repeat_learning_rate : learning_rate);
  c.gate.discount = static_cast<float>(discount);
  c.gate.polyak = static_cast<float>(polyak);
  c.gate.target = gate_target_from_string(gate_target);
  c.gate.choices = gate_choices();
  c.gate.discount_by_length = gate_chooses_repeat(algorithm);
  c.gate_chooses_repeat = gate_chooses_repeat(algorithm);
  c.rewards = reward_config(max_action);
  c.batch_size = batch_size;
  c.parallel_updates = parallel_updates;
  c.replay_capacity = replay_capacity;
  c.start_steps = start_steps;
  return c;
}

SimConfig TrainConfig::sim_config() const {
  SimConfig c;
  c.seed = seed;
  c.total_steps = steps;
  c.start_steps = start_steps;
  c.eval_frequency = eval_frequency;
  c.eval_episodes = eval_episodes;
  c.sync = sync;
  c.decision_budget = decision_budget;
  c.budget_penalty = budget_penalty;
  c.actor_group = static_cast<std::uint32_t>(actor_group);
  c.actor_groups = static_cast<std::uint32_t>(actor_groups);
  return c;
}

TrainConfig resolve_config(const std::string& config_file, const std::vector<std::string>& overrides) {
  TrainConfig config;
  if (!config_file.empty()) config.load_yaml_file(config_file);
  for (const auto& assignment : overrides) config.apply_override(assignment);
  config.validate();
  return config;
}

TrainConfig resolve_run_config(const std::string& config_file, const RunArguments& arguments) {
  std::vector<std::string> assignments;
  const std::pair<const char*, const std::optional<std::string>*> named[] = {
      {"env", &arguments.env}, {"algo", &arguments.algo}, {"seed", &arguments.seed}, {"steps", &arguments.steps}};
  for (const auto& [key, value] : named) {
    if (*value) assignments.push_back(std::string(key) + "=" + **value);
  }
  assignments.insert(assignments.end(), arguments.overrides.begin(), arguments.overrides.end());
  return resolve_config(config_file, assignments);
}

TrainConfig group_config(const std::string& learner_yaml, int group) {
  TrainConfig config;
  config.load_yaml_text(learner_yaml);
  if (config.sync) throw InvalidInput("sync: the learner's run is in sync mode; actor groups join asynchronous runs only");
  config.actor_group = group;
  config.seed += static_cast<std::uint64_t>(std::max(group, 0));
  config.validate();
  return config;
}

std::vector<std::string> split_overrides(const std::string& text) {
  std::string spaced = text;
  for (char& c : spaced) {
    if (c == ';') c = ' ';
  }
  std::istringstream in(spaced);
  std::vector<std::string> out;
  std::string item;
  while (in >> item) out.push_back(item);
  return out;
}

}  // namespace tla
