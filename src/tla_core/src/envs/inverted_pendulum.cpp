#include "tla_core/envs/inverted_pendulum.h"

#include <mujoco/mujoco.h>

#include <cmath>

namespace tla {

InvertedPendulum::InvertedPendulum() : MujocoEnv("InvertedPendulum-v2", "inverted_pendulum.xml", 2, 4) {}

void InvertedPendulum::observe(Vector& out) const {
  out << static_cast<float>(data()->qpos[0]), static_cast<float>(data()->qpos[1]),
      static_cast<float>(data()->qvel[0]), static_cast<float>(data()->qvel[1]);
}

MujocoEnv::Outcome InvertedPendulum::outcome(const Vector&, double) const {
  Outcome o;
  o.reward = 1.0;
  bool finite = true;
  for (int i = 0; i < 2; ++i) finite = finite && std::isfinite(data()->qpos[i]) && std::isfinite(data()->qvel[i]);
  o.terminal = !finite || std::abs(data()->qpos[1]) > 0.2;
  return o;
}

void InvertedPendulum::add_reset_noise() { add_uniform_noise_to_state(0.01); }

}  // namespace tla
