#include "tla_core/envs/ant.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

namespace tla {
namespace {

double clipped_force(double f) { return std::clamp(f, -1.0, 1.0); }

}  // namespace

Ant::Ant(bool zero_contact_forces)
    : MujocoEnv("Ant-v2", "ant.xml", 5, 111), zero_contact_forces_(zero_contact_forces) {
  torso_ = mj_name2id(model(), mjOBJ_BODY, "torso");
}

// cfrc_ext stays zero after mj_step unless the constraint forces are propagated to the bodies.
void Ant::after_physics() {
  if (!zero_contact_forces_) mj_rnePostConstraint(model(), mutable_data());
}

double Ant::forward_position() const { return data()->xpos[3 * torso_]; }

void Ant::observe(Vector& out) const {
  const mjData* d = data();
  const int nq = model()->nq, nv = model()->nv, forces = 6 * model()->nbody;
  int k = 0;
  for (int i = 2; i < nq; ++i) out[k++] = static_cast<float>(d->qpos[i]);
  for (int i = 0; i < nv; ++i) out[k++] = static_cast<float>(d->qvel[i]);
  for (int i = 0; i < forces; ++i) out[k++] = static_cast<float>(clipped_force(d->cfrc_ext[i]));
}

MujocoEnv::Outcome Ant::outcome(const Vector& action, double position_before) const {
  const mjData* d = data();
  double contact_cost = 0.0;
  for (int i = 0; i < 6 * model()->nbody; ++i) contact_cost += clipped_force(d->cfrc_ext[i]) * clipped_force(d->cfrc_ext[i]);
  Outcome o;
  o.reward = forward_reward(action, position_before, 1.0, 0.5) - 0.5e-3 * contact_cost;
  bool finite = true;
  for (int i = 0; i < model()->nq; ++i) finite = finite && std::isfinite(d->qpos[i]);
  for (int i = 0; i < model()->nv; ++i) finite = finite && std::isfinite(d->qvel[i]);
  const double z = d->qpos[2];
  o.terminal = !(finite && z >= 0.2 && z <= 1.0);
  return o;
}

void Ant::add_reset_noise() { add_uniform_normal_noise_to_state(0.1, 0.1); }

}  // namespace tla
