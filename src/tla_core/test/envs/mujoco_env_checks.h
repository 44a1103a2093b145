// Checks every MuJoCo env must pass, shared by the per-env tests.
#pragma once

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <limits>

#include "tla_core/common/error.h"
#include "tla_core/envs/mujoco_env.h"

namespace tla::testing {

// Sum of body masses (the world body has none).
inline double total_mass(const MujocoEnv& env) {
  double mass = 0.0;
  for (int b = 0; b < env.model()->nbody; ++b) mass += env.model()->body_mass[b];
  return mass;
}

// Mass of a capsule of radius r whose cylinder part is h long, at MuJoCo's default density 1000.
inline double capsule_mass(double r, double h) { return 1000.0 * (M_PI * r * r * h + 4.0 / 3.0 * M_PI * r * r * r); }

inline Vector zero_action(const Env& env) { return Vector::Zero(env.action_spec().size()); }

// The same seed gives the same trajectory, another seed a different one.
inline void expect_seeded(Env& a, Env& b, int steps) {
  Vector oa = a.reset(11), ob = b.reset(11);
  EXPECT_EQ(oa, ob);
  Vector action = Vector::Constant(a.action_spec().size(), 0.3f).cwiseMin(a.action_spec().high);
  for (int i = 0; i < steps; ++i) {
    const StepResult ra = a.step(action), rb = b.step(action);
    EXPECT_EQ(ra.observation, rb.observation);
    EXPECT_EQ(ra.reward, rb.reward);
  }
  EXPECT_NE(a.reset(11), b.reset(12));
}

inline void expect_rejects_bad_actions(Env& env) {
  env.reset(0);
  Vector nan = zero_action(env);
  nan[0] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(env.step(nan), InvalidInput);
  EXPECT_THROW(env.step(Vector::Zero(env.action_spec().size() + 1)), InvalidInput);
}

// Reset noise stays within +-bound around the model's initial qpos (and qvel around 0).
inline void expect_uniform_reset_noise(MujocoEnv& env, double bound) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    env.reset(seed);
    for (int i = 0; i < env.model()->nq; ++i) {
      EXPECT_LE(std::abs(env.data()->qpos[i] - env.model()->qpos0[i]), bound);
    }
    for (int i = 0; i < env.model()->nv; ++i) EXPECT_LE(std::abs(env.data()->qvel[i]), bound);
  }
}

}  // namespace tla::testing
