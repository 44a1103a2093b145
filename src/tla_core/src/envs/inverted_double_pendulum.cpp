#include "tla_core/envs/inverted_double_pendulum.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

namespace tla {

InvertedDoublePendulum::InvertedDoublePendulum()
    : MujocoEnv("InvertedDoublePendulum-v2", "inverted_double_pendulum.xml", 5, 11) {}

void InvertedDoublePendulum::observe(Vector& out) const {
  const mjData* d = data();
  const auto clip = [](double v) { return static_cast<float>(std::clamp(v, -10.0, 10.0)); };
  out << static_cast<float>(d->qpos[0]), static_cast<float>(std::sin(d->qpos[1])),
      static_cast<float>(std::sin(d->qpos[2])), static_cast<float>(std::cos(d->qpos[1])),
      static_cast<float>(std::cos(d->qpos[2])), clip(d->qvel[0]), clip(d->qvel[1]), clip(d->qvel[2]),
      clip(d->qfrc_constraint[0]), clip(d->qfrc_constraint[1]), clip(d->qfrc_constraint[2]);
}

MujocoEnv::Outcome InvertedDoublePendulum::outcome(const Vector&, double) const {
  const mjData* d = data();
  const int tip = mj_name2id(model(), mjOBJ_SITE, "tip");
  const double x = d->site_xpos[3 * tip];
  const double y = d->site_xpos[3 * tip + 2];
  const double distance_penalty = 0.01 * x * x + (y - 2.0) * (y - 2.0);
  const double velocity_penalty = 1e-3 * d->qvel[1] * d->qvel[1] + 5e-3 * d->qvel[2] * d->qvel[2];
  Outcome o;
  o.reward = 10.0 - distance_penalty - velocity_penalty;
  o.terminal = y <= 1.0;
  return o;
}

void InvertedDoublePendulum::add_reset_noise() { add_uniform_normal_noise_to_state(0.1, 0.1); }

}  // namespace tla
