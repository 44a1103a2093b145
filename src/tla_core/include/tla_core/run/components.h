// The parts of a run built from its config, the same way for the in-process trainer and for
// every node of the graph: the sim's driver and its envs, the learner, the slow and fast
// policies, the gate, the shapes of the parameters each layer acts with, and the MACs of the
// passes each decision runs.
#pragma once

#include <memory>

#include "tla_core/agents/actor_policy.h"
#include "tla_core/agents/gate_policy.h"
#include "tla_core/run/sim_driver.h"
#include "tla_core/run/train_config.h"
#include "tla_core/tla/learner.h"
#include "tla_core/tla/switch.h"

namespace tla {

// Component names that seed each random stream (shared with the nodes).
namespace streams {
inline constexpr const char* kSlowPolicy = "slow_policy";
inline constexpr const char* kFastPolicy = "fast_policy";
inline constexpr const char* kSwitch = "switch";
}  // namespace streams

// What the components need of the run's env, read off one env built from the config.
struct EnvShape {
  int state_dim = 0;
  int action_dim = 0;
  float max_action = 1.0f;
  int discrete_states = 0;   // gridworlds only
  int discrete_actions = 0;  // gridworlds only
};
EnvShape env_shape(const TrainConfig& config);

// The sim: a training env and an evaluation env, stepped as the config says.
std::unique_ptr<SimDriver> make_sim_driver(const TrainConfig& config);
std::unique_ptr<Learner> make_learner(const TrainConfig& config);
// stream: streams::kSlowPolicy or streams::kFastPolicy.
std::unique_ptr<Policy> make_policy(const TrainConfig& config, const char* stream);
std::unique_ptr<GateChooser> make_gate(const TrainConfig& config);

// The parameters the policies act with, zero-valued (networks, or Q-tables for tabular agents).
Mlp actor_shape(const TrainConfig& config);
Mlp gate_shape(const TrainConfig& config);

// MACs of the forward passes the algorithm runs at a window start and at a fast step (zero for
// the tabular agents, which look values up).
MacCosts mac_costs(const TrainConfig& config);

// The switch of the algorithm: fixed windows, or TempoRL's chosen lengths.
TlaSwitch make_switch(const TrainConfig& config);

}  // namespace tla
