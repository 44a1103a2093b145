#include "tla_core/envs/c_api.h"

#include <algorithm>
#include <cstring>
#include <exception>
#include <memory>
#include <string>

#include "tla_core/common/error.h"
#include "tla_core/envs/registry.h"

struct TlaEnv {
  std::unique_ptr<tla::Env> env;
};

namespace {

void write_error(const std::string& message, char* error, size_t error_size) {
  if (error == nullptr || error_size == 0) return;
  const size_t length = std::min(message.size(), error_size - 1);
  std::memcpy(error, message.data(), length);
  error[length] = '\0';
}

void copy_vector(const tla::Vector& values, float* out) {
  std::memcpy(out, values.data(), sizeof(float) * static_cast<size_t>(values.size()));
}

// Runs `body`, turning any exception into -1 and its message.
template <typename Body>
int guarded(Body&& body, char* error, size_t error_size) {
  try {
    body();
    return 0;
  } catch (const std::exception& e) {
    write_error(e.what(), error, error_size);
    return -1;
  }
}

}  // namespace

extern "C" {

TlaEnv* tla_env_new(const char* name, char* error, size_t error_size) {
  auto handle = std::make_unique<TlaEnv>();
  const int status = guarded(
      [&] {
        if (name == nullptr) throw tla::InvalidInput("name: expected an env name, got NULL");
        handle->env = tla::make_env(name);
      },
      error, error_size);
  return status == 0 ? handle.release() : nullptr;
}

void tla_env_free(TlaEnv* env) { delete env; }

int tla_env_observation_size(const TlaEnv* env) { return env->env->observation_spec().size(); }
int tla_env_action_size(const TlaEnv* env) { return env->env->action_spec().size(); }
int tla_env_max_episode_steps(const TlaEnv* env) { return env->env->max_episode_steps(); }

void tla_env_action_bounds(const TlaEnv* env, float* low, float* high) {
  copy_vector(env->env->action_spec().low, low);
  copy_vector(env->env->action_spec().high, high);
}

int tla_env_reset(TlaEnv* env, unsigned long long seed, int reseed, float* observation, char* error,
                  size_t error_size) {
  return guarded([&] { copy_vector(reseed ? env->env->reset(seed) : env->env->reset(), observation); },
                 error, error_size);
}

int tla_env_step(TlaEnv* env, const float* action, int action_size, float* observation, double* reward,
                 int* terminal, int* truncated, char* error, size_t error_size) {
  return guarded(
      [&] {
        if (action_size != tla_env_action_size(env)) {
          throw tla::InvalidInput("action: expected " + std::to_string(tla_env_action_size(env)) +
                                  " values, got " + std::to_string(action_size));
        }
        const tla::StepResult& result = env->env->step(Eigen::Map<const tla::Vector>(action, action_size));
        copy_vector(result.observation, observation);
        *reward = result.reward;
        *terminal = result.terminal ? 1 : 0;
        *truncated = result.truncated ? 1 : 0;
      },
      error, error_size);
}

}  // extern "C"
