#include "tla_core/envs/registry.h"

#include <functional>
#include <map>

#include "tla_core/common/error.h"
#include "tla_core/envs/ant.h"
#include "tla_core/envs/gridworld.h"
#include "tla_core/envs/half_cheetah.h"
#include "tla_core/envs/hopper.h"
#include "tla_core/envs/inverted_double_pendulum.h"
#include "tla_core/envs/inverted_pendulum.h"
#include "tla_core/envs/lunar_lander.h"
#include "tla_core/envs/mountain_car.h"
#include "tla_core/envs/pendulum.h"
#include "tla_core/envs/walker2d.h"

namespace tla {
namespace {

const std::map<std::string, std::function<std::unique_ptr<Env>(const EnvOptions&)>>& factories() {
  static const std::map<std::string, std::function<std::unique_ptr<Env>(const EnvOptions&)>> table = {
      {"Pendulum-v1", [](const EnvOptions&) { return std::make_unique<Pendulum>(); }},
      {"MountainCarContinuous-v0", [](const EnvOptions&) { return std::make_unique<MountainCar>(); }},
      {"InvertedPendulum-v2", [](const EnvOptions&) { return std::make_unique<InvertedPendulum>(); }},
      {"InvertedDoublePendulum-v2", [](const EnvOptions&) { return std::make_unique<InvertedDoublePendulum>(); }},
      {"Hopper-v2", [](const EnvOptions&) { return std::make_unique<Hopper>(); }},
      {"Walker2d-v2", [](const EnvOptions&) { return std::make_unique<Walker2d>(); }},
      {"HalfCheetah-v2", [](const EnvOptions&) { return std::make_unique<HalfCheetah>(); }},
      {"Ant-v2", [](const EnvOptions& o) { return std::make_unique<Ant>(o.zero_contact_forces); }},
      {"LunarLanderContinuous-v2", [](const EnvOptions&) { return std::make_unique<LunarLander>(); }},
      {"Gridworld-Straight", [](const EnvOptions&) { return std::make_unique<Gridworld>(straight_layout()); }},
      {"Gridworld-Slalom", [](const EnvOptions&) { return std::make_unique<Gridworld>(slalom_layout()); }},
      {"Gridworld-Combined", [](const EnvOptions&) { return std::make_unique<Gridworld>(combined_layout()); }},
  };
  return table;
}

}  // namespace

std::vector<std::string> known_envs() {
  std::vector<std::string> names;
  for (const auto& entry : factories()) names.push_back(entry.first);
  return names;
}

std::unique_ptr<Env> make_env(const std::string& name, const EnvOptions& options) {
  const auto it = factories().find(name);
  if (it == factories().end()) {
    std::string list;
    for (const auto& known : known_envs()) list += (list.empty() ? "" : ", ") + known;
    throw InvalidInput("env: unknown environment '" + name + "'; known: " + list);
  }
  return it->second(options);
}

}  // namespace tla
