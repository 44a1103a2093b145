// InvertedDoublePendulum-v2: two poles on a cart; alive bonus 10 minus tip distance and joint-speed penalties; ends when the tip falls to y <= 1.
#pragma once

#include "tla_core/envs/mujoco_env.h"

namespace tla {

class InvertedDoublePendulum final : public MujocoEnv {
 public:
  InvertedDoublePendulum();

 protected:
  void observe(Vector& out) const override;
  Outcome outcome(const Vector& action, double position_before) const override;
  void add_reset_noise() override;
};

}  // namespace tla
