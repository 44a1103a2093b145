// Walker2d-v2: a planar biped; forward speed + 1 alive - 1e-3 sum(a^2); ends when the torso
// leaves 0.8 < height < 2.0 or tilts beyond 1 rad.
#pragma once

#include "tla_core/envs/mujoco_env.h"

namespace tla {

class Walker2d final : public MujocoEnv {
 public:
  Walker2d();

 protected:
  void observe(Vector& out) const override;
  Outcome outcome(const Vector& action, double position_before) const override;
};

}  // namespace tla
