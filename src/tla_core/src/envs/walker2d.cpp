#include "tla_core/envs/walker2d.h"

#include <mujoco/mujoco.h>

namespace tla {

Walker2d::Walker2d() : MujocoEnv("Walker2d-v2", "walker2d.xml", 4, 17) {}

void Walker2d::observe(Vector& out) const { positions_and_velocities(1, 10.0, out); }

MujocoEnv::Outcome Walker2d::outcome(const Vector& action, double position_before) const {
  const mjData* d = data();
  Outcome o;
  o.reward = forward_reward(action, position_before, 1.0, 1e-3);
  const double height = d->qpos[1], angle = d->qpos[2];
  o.terminal = !(height > 0.8 && height < 2.0 && angle > -1.0 && angle < 1.0);
  return o;
}

}  // namespace tla
