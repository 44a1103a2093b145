// Environments by name.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tla_core/envs/env.h"

namespace tla {

// What a run may change of an env beyond its name (TrainConfig::env_options).
struct EnvOptions {
  bool zero_contact_forces = false;  // Ant-v2: the contact forces stay zero (envs/ant.h)
};

std::vector<std::string> known_envs();
// Throws InvalidInput listing the known names for an unknown one.
std::unique_ptr<Env> make_env(const std::string& name, const EnvOptions& options = {});

}  // namespace tla
