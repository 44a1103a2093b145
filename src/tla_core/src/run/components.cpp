#include "tla_core/run/components.h"

#include "tla_core/agents/q_table.h"
#include "tla_core/agents/tabular_policy.h"
#include "tla_core/envs/registry.h"
#include "tla_core/tla/tabular_learner.h"
#include "tla_core/tla/tla_learner.h"

namespace tla {
namespace {

// The one place a component builds the run's env (for a MuJoCo env, a model load).
std::unique_ptr<Env> run_env(const TrainConfig& config) { return make_env(config.env, config.env_options()); }

bool tabular(const TrainConfig& config) { return is_tabular(config.algo); }

}  // namespace

EnvShape env_shape(const TrainConfig& config) {
  const auto env = run_env(config);
  return EnvShape{env->observation_spec().size(), env->action_spec().size(), env->action_spec().high[0],
                  env->discrete_states(), env->discrete_actions()};
}

std::unique_ptr<SimDriver> make_sim_driver(const TrainConfig& config) {
  return std::make_unique<SimDriver>(run_env(config), run_env(config), config.sim_config());
}

std::unique_ptr<Learner> make_learner(const TrainConfig& config) {
  if (tabular(config)) return std::make_unique<TabularLearner>(run_env(config), config.tabular_config());
  const EnvShape env = env_shape(config);
  return std::make_unique<TlaLearner>(env.state_dim, env.action_dim, env.max_action, config.learner_config(env.max_action),
                                      config.seed);
}

std::unique_ptr<Policy> make_policy(const TrainConfig& config, const char* stream) {
  const EpisodeRng rng(config.seed, stream);
  if (tabular(config)) return std::make_unique<TabularPolicy>(run_env(config), static_cast<float>(config.tabular_epsilon), rng);
  const EnvShape env = env_shape(config);
  return std::make_unique<ActorPolicy>(env.action_dim, env.max_action, static_cast<float>(config.exploration_noise), rng);
}

std::unique_ptr<GateChooser> make_gate(const TrainConfig& config) {
  const EpisodeRng rng(config.seed, streams::kSwitch);
  const auto epsilon = static_cast<float>(config.gate_epsilon);
  std::unique_ptr<GateChooser> learned;
  if (tabular(config)) {
    learned = std::make_unique<TabularGatePolicy>(run_env(config), epsilon, rng);
  } else {
    learned = std::make_unique<GatePolicy>(epsilon, rng, config.gate_choices());
  }
  if (config.eval_gate == "learned") return learned;
  return std::make_unique<FixedEvaluationGate>(std::move(learned), config.eval_gate == "open");
}

namespace {

Mlp actor_shape(const TrainConfig& config, const EnvShape& env) {
  if (tabular(config)) return make_q_table(env.discrete_states, env.discrete_actions);
  std::vector<int> sizes{env.state_dim};
  sizes.insert(sizes.end(), config.hidden.begin(), config.hidden.end());
  sizes.push_back(env.action_dim);
  return Mlp(sizes, OutputActivation::kTanh, env.max_action);
}

Mlp gate_shape(const TrainConfig& config, const EnvShape& env) {
  if (tabular(config)) return make_q_table(env.discrete_states * env.discrete_actions, 2);
  std::vector<int> sizes{env.state_dim + env.action_dim};
  sizes.insert(sizes.end(), config.hidden.begin(), config.hidden.end());
  sizes.push_back(config.gate_choices());
  return Mlp(sizes, OutputActivation::kLinear);
}

}  // namespace

Mlp actor_shape(const TrainConfig& config) { return actor_shape(config, env_shape(config)); }

Mlp gate_shape(const TrainConfig& config) { return gate_shape(config, env_shape(config)); }

MacCosts mac_costs(const TrainConfig& config) {
  const Algorithm algorithm = config.algo;
  if (is_tabular(algorithm)) return MacCosts{};
  const EnvShape env = env_shape(config);
  const std::uint64_t actor = actor_shape(config, env).macs_per_sample();
  const std::uint64_t gate = gate_shape(config, env).macs_per_sample();
  const Layers layers = layers_of(algorithm);
  if (gate_chooses_repeat(algorithm)) return MacCosts{actor + gate, 0};
  return MacCosts{(layers.slow ? actor : 0) + (layers.gate ? gate : 0), layers.fast ? actor : 0};
}

TlaSwitch make_switch(const TrainConfig& config) {
  const Algorithm algorithm = config.algo;
  return TlaSwitch(window_period(algorithm, config.slow_period), mac_costs(config), gate_chooses_repeat(algorithm));
}

}  // namespace tla
