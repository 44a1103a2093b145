// Environments by name.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tla_core/envs/env.h"

namespace tla {

std::vector<std::string> known_envs();
// Throws InvalidInput listing the known names for an unknown one.
std::unique_ptr<Env> make_env(const std::string& name);

}  // namespace tla
