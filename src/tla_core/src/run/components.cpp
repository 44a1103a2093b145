#include "tla_core/run/components.h"

#include "tla_core/agents/q_table.h"
#include "tla_core/agents/tabular_policy.h"
#include "tla_core/envs/registry.h"
#include "tla_core/tla/tabular_learner.h"
#include "tla_core/tla/tla_learner.h"

namespace tla {
namespace {

struct EnvFacts {
  int state_dim;
  int action_dim;
  float max_action;
};

EnvFacts env_facts(const TrainConfig& config) {
  const auto env = make_env(config.env, config.env_options());
  return EnvFacts{env->observation_spec().size(), env->action_spec().size(), env->action_spec().high[0]};
}

bool tabular(const TrainConfig& config) { return is_tabular(config.algo); }

}  // namespace

std::unique_ptr<Learner> make_learner(const TrainConfig& config) {
  if (tabular(config)) return std::make_unique<TabularLearner>(make_env(config.env, config.env_options()), config.tabular_config());
  const EnvFacts facts = env_facts(config);
  return std::make_unique<TlaLearner>(facts.state_dim, facts.action_dim, facts.max_action,
                                      config.learner_config(facts.max_action), config.seed);
}

std::unique_ptr<Policy> make_policy(const TrainConfig& config, const char* stream) {
  const EpisodeRng rng(config.seed, stream);
  if (tabular(config)) {
    return std::make_unique<TabularPolicy>(make_env(config.env, config.env_options()), static_cast<float>(config.tabular_epsilon), rng);
  }
  const EnvFacts facts = env_facts(config);
  return std::make_unique<ActorPolicy>(facts.action_dim, facts.max_action, static_cast<float>(config.exploration_noise),
                                       rng);
}

std::unique_ptr<GateChooser> make_gate(const TrainConfig& config) {
  const EpisodeRng rng(config.seed, streams::kSwitch);
  const auto epsilon = static_cast<float>(config.gate_epsilon);
  if (tabular(config)) return std::make_unique<TabularGatePolicy>(make_env(config.env, config.env_options()), epsilon, rng);
  return std::make_unique<GatePolicy>(epsilon, rng, config.gate_choices());
}

Mlp actor_shape(const TrainConfig& config) {
  const auto env = make_env(config.env, config.env_options());
  if (tabular(config)) return make_q_table(env->discrete_states(), env->discrete_actions());
  std::vector<int> sizes{env->observation_spec().size()};
  sizes.insert(sizes.end(), config.hidden.begin(), config.hidden.end());
  sizes.push_back(env->action_spec().size());
  return Mlp(sizes, OutputActivation::kTanh, env->action_spec().high[0]);
}

Mlp gate_shape(const TrainConfig& config) {
  const auto env = make_env(config.env, config.env_options());
  if (tabular(config)) return make_q_table(env->discrete_states() * env->discrete_actions(), 2);
  std::vector<int> sizes{env->observation_spec().size() + env->action_spec().size()};
  sizes.insert(sizes.end(), config.hidden.begin(), config.hidden.end());
  sizes.push_back(config.gate_choices());
  return Mlp(sizes, OutputActivation::kLinear);
}

MacCosts mac_costs(const TrainConfig& config) {
  const Algorithm algorithm = config.algo;
  if (is_tabular(algorithm)) return MacCosts{};
  const std::uint64_t actor = actor_shape(config).macs_per_sample();
  const std::uint64_t gate = gate_shape(config).macs_per_sample();
  const Layers layers = layers_of(algorithm);
  if (gate_chooses_repeat(algorithm)) return MacCosts{actor + gate, 0};
  return MacCosts{(layers.slow ? actor : 0) + (layers.gate ? gate : 0), layers.fast ? actor : 0};
}

TlaSwitch make_switch(const TrainConfig& config) {
  const Algorithm algorithm = config.algo;
  return TlaSwitch(window_period(algorithm, config.slow_period), mac_costs(config), gate_chooses_repeat(algorithm));
}

}  // namespace tla
