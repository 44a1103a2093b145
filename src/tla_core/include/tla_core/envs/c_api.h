// A C interface to the project's envs, for tools outside C++ (Python through ctypes: the
// PyTorch TD3 of bench/torch_td3_env.py steps our envs with it). No exception crosses it: a
// function that fails returns NULL or -1 and writes why into `error` (at most error_size bytes,
// NUL-terminated), naming the field and what was expected.
#pragma once

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct TlaEnv TlaEnv;

// An env by its registry name (envs/registry.h); NULL for an unknown name.
TlaEnv* tla_env_new(const char* name, char* error, size_t error_size);
void tla_env_free(TlaEnv* env);
int tla_env_observation_size(const TlaEnv* env);
int tla_env_action_size(const TlaEnv* env);
int tla_env_max_episode_steps(const TlaEnv* env);
// The action space's bounds, action_size floats each.
void tla_env_action_bounds(const TlaEnv* env, float* low, float* high);

// Resets; with reseed != 0 the env's random stream starts afresh from seed (Env::reset(seed)),
// else it continues. Writes observation_size floats to observation. 0, or -1 on failure.
int tla_env_reset(TlaEnv* env, unsigned long long seed, int reseed, float* observation, char* error,
                  size_t error_size);
// One step with action_size floats. Writes the next observation, the reward and whether the
// step ended the episode in a terminal state or at the time limit. 0, or -1 (a wrong action
// size, a non-finite action) with the env unchanged.
int tla_env_step(TlaEnv* env, const float* action, int action_size, float* observation, double* reward,
                 int* terminal, int* truncated, char* error, size_t error_size);

#ifdef __cplusplus
}
#endif
