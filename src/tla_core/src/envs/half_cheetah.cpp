#include "tla_core/envs/half_cheetah.h"

#include <mujoco/mujoco.h>

#include <limits>

namespace tla {

HalfCheetah::HalfCheetah() : MujocoEnv("HalfCheetah-v2", "half_cheetah.xml", 5, 17) {}

void HalfCheetah::observe(Vector& out) const {
  positions_and_velocities(1, std::numeric_limits<double>::infinity(), out);
}

MujocoEnv::Outcome HalfCheetah::outcome(const Vector& action, double position_before) const {
  Outcome o;
  o.reward = forward_reward(action, position_before, 0.0, 0.1);
  return o;
}

void HalfCheetah::add_reset_noise() { add_uniform_normal_noise_to_state(0.1, 0.1); }

}  // namespace tla
