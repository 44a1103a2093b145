#include "tla_core/envs/hopper.h"

#include <mujoco/mujoco.h>

#include <cmath>

namespace tla {

Hopper::Hopper() : MujocoEnv("Hopper-v2", "hopper.xml", 4, 11) {}

void Hopper::observe(Vector& out) const { positions_and_velocities(1, 10.0, out); }

MujocoEnv::Outcome Hopper::outcome(const Vector& action, double position_before) const {
  const mjData* d = data();
  Outcome o;
  o.reward = forward_reward(action, position_before, 1.0, 1e-3);
  // Healthy: every state entry finite, all but the first two below 100 in magnitude, the
  // torso above 0.7 and tilted by less than 0.2 rad.
  bool healthy = true;
  const int nq = model()->nq, nv = model()->nv;
  for (int i = 0; i < nq + nv; ++i) {
    const double s = i < nq ? d->qpos[i] : d->qvel[i - nq];
    healthy = healthy && std::isfinite(s) && (i < 2 || std::abs(s) < 100.0);
  }
  const double height = d->qpos[1], angle = d->qpos[2];
  healthy = healthy && height > 0.7 && std::abs(angle) < 0.2;
  o.terminal = !healthy;
  return o;
}

}  // namespace tla
