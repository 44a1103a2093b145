// Ant-v2: a quadruped on a free joint; forward speed of the torso - 0.5 sum(a^2) - 0.5e-3
// sum(clipped contact forces^2) + 1 alive; ends when the torso leaves 0.2 <= z <= 1.0. The
// observation includes the external contact forces of all 14 bodies (computed after stepping).
// With zero_contact_forces they stay zero, in the observation and the cost, as Gym 0.21 on
// mujoco-py 2.x returned them (it never propagated the constraint forces to cfrc_ext): the
// setting the paper's Ant most likely ran with.
#pragma once

#include "tla_core/envs/mujoco_env.h"

namespace tla {

class Ant final : public MujocoEnv {
 public:
  explicit Ant(bool zero_contact_forces = false);

 protected:
  void observe(Vector& out) const override;
  Outcome outcome(const Vector& action, double position_before) const override;
  double forward_position() const override;
  void add_reset_noise() override;
  void after_physics() override;

 private:
  int torso_ = 0;
  bool zero_contact_forces_;
};

}  // namespace tla
