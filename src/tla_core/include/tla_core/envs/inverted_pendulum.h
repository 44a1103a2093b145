// InvertedPendulum-v2: a cart-pole on a rail; +1 per step while the pole stays within 0.2 rad.
#pragma once

#include "tla_core/envs/mujoco_env.h"

namespace tla {

class InvertedPendulum final : public MujocoEnv {
 public:
  InvertedPendulum();

 protected:
  void observe(Vector& out) const override;
  Outcome outcome(const Vector& action, double position_before) const override;
  void add_reset_noise() override;
};

}  // namespace tla
