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

// Whether qpos[i] is part of a free joint's orientation quaternion (MuJoCo renormalises those
// when the state is set, so their noise is not the raw uniform draw).
inline bool is_quaternion(const mjModel* model, int i) {
  for (int j = 0; j < model->njnt; ++j) {
    const int start = model->jnt_qposadr[j];
    if (model->jnt_type[j] == mjJNT_FREE && i >= start + 3 && i < start + 7) return true;
  }
  return false;
}

// qpos uniform within +-qpos_bound of the model's initial qpos; qvel normal with the given
// standard deviation (checked on the sample of 50 resets).
inline void expect_uniform_normal_reset_noise(MujocoEnv& env, double qpos_bound, double qvel_stddev) {
  double sum_sq = 0.0;
  int count = 0;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    env.reset(seed);
    for (int i = 0; i < env.model()->nq; ++i) {
      if (is_quaternion(env.model(), i)) continue;
      EXPECT_LE(std::abs(env.data()->qpos[i] - env.model()->qpos0[i]), qpos_bound);
    }
    for (int i = 0; i < env.model()->nv; ++i, ++count) sum_sq += env.data()->qvel[i] * env.data()->qvel[i];
  }
  EXPECT_NEAR(std::sqrt(sum_sq / count), qvel_stddev, 0.25 * qvel_stddev);
}

}  // namespace tla::testing
