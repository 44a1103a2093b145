#include "tla_core/envs/mountain_car.h"

#include <algorithm>
#include <cmath>

namespace tla {

MountainCar::MountainCar() {
  observation_spec_.low = Vector(2);
  observation_spec_.low << static_cast<float>(kMinPosition), static_cast<float>(-kMaxSpeed);
  observation_spec_.high = Vector(2);
  observation_spec_.high << static_cast<float>(kMaxPosition), static_cast<float>(kMaxSpeed);
  action_spec_.low = Vector::Constant(1, -1.0f);
  action_spec_.high = Vector::Constant(1, 1.0f);
}

Vector MountainCar::reset() {
  position_ = rng_.uniform(-0.6, -0.4);
  velocity_ = 0.0;
  steps_ = 0;
  Vector obs;
  observe(obs);
  return obs;
}

void MountainCar::set_state(double position, double velocity) {
  position_ = position;
  velocity_ = velocity;
}

const StepResult& MountainCar::step(const Vector& action) {
  validate_action(action, action_spec_);
  const double a = static_cast<double>(action[0]);
  const double force = std::clamp(a, -1.0, 1.0);
  velocity_ = std::clamp(velocity_ + force * kPower - 0.0025 * std::cos(3.0 * position_), -kMaxSpeed, kMaxSpeed);
  position_ = std::clamp(position_ + velocity_, kMinPosition, kMaxPosition);
  if (position_ == kMinPosition && velocity_ < 0.0) velocity_ = 0.0;  // the left wall stops the car
  ++steps_;
  StepResult& result = result_;
  result.terminal = position_ >= kGoalPosition && velocity_ >= kGoalVelocity;
  // The control cost uses the action as given, before clipping (as Gym does).
  result.reward = (result.terminal ? 100.0 : 0.0) - 0.1 * a * a;
  result.truncated = !result.terminal && steps_ >= kMaxSteps;
  observe(result.observation);
  return result;
}

void MountainCar::observe(Vector& out) const {
  out.resize(2);
  out << static_cast<float>(position_), static_cast<float>(velocity_);
}

}  // namespace tla
