// Hopper-v2: a planar one-legged hopper; forward speed + 1 alive - 1e-3 sum(a^2); ends when it falls (height <= 0.7, |angle| >= 0.2) or the state blows up.
#pragma once

#include "tla_core/envs/mujoco_env.h"

namespace tla {

class Hopper final : public MujocoEnv {
 public:
  Hopper();

 protected:
  void observe(Vector& out) const override;
  Outcome outcome(const Vector& action, double position_before) const override;
};

}  // namespace tla
