// HalfCheetah-v2: a planar runner; forward speed - 0.1 sum(a^2); never terminates.
#pragma once

#include "tla_core/envs/mujoco_env.h"

namespace tla {

class HalfCheetah final : public MujocoEnv {
 public:
  HalfCheetah();

 protected:
  void observe(Vector& out) const override;
  Outcome outcome(const Vector& action, double position_before) const override;
  void add_reset_noise() override;
};

}  // namespace tla
