#include "tla_core/envs/pendulum.h"

#include <algorithm>
#include <cmath>

namespace tla {
namespace {

double angle_normalize(double x) {
  // ((x + pi) mod 2pi) - pi with Python's sign convention for mod.
  const double two_pi = 2.0 * M_PI;
  double m = std::fmod(x + M_PI, two_pi);
  if (m < 0) m += two_pi;
  return m - M_PI;
}

}  // namespace

Pendulum::Pendulum() {
  observation_spec_.low = Vector(3);
  observation_spec_.low << -1.0f, -1.0f, static_cast<float>(-kMaxSpeed);
  observation_spec_.high = -observation_spec_.low;
  action_spec_.low = Vector::Constant(1, static_cast<float>(-kMaxTorque));
  action_spec_.high = Vector::Constant(1, static_cast<float>(kMaxTorque));
}

Vector Pendulum::reset(std::uint64_t seed) {
  rng_ = Rng(seed);
  return reset();
}

Vector Pendulum::reset() {
  theta_ = rng_.uniform(-M_PI, M_PI);
  theta_dot_ = rng_.uniform(-1.0, 1.0);
  steps_ = 0;
  Vector obs;
  observe(obs);
  return obs;
}

void Pendulum::set_state(double theta, double theta_dot) {
  theta_ = theta;
  theta_dot_ = theta_dot;
}

const StepResult& Pendulum::step(const Vector& action) {
  validate_action(action, action_spec_);
  const double u = std::clamp(static_cast<double>(action[0]), -kMaxTorque, kMaxTorque);
  const double cost = std::pow(angle_normalize(theta_), 2) + 0.1 * theta_dot_ * theta_dot_ + 0.001 * u * u;
  const double accel = 3.0 * kGravity / (2.0 * kLength) * std::sin(theta_) + 3.0 / (kMass * kLength * kLength) * u;
  theta_dot_ = std::clamp(theta_dot_ + accel * kDt, -kMaxSpeed, kMaxSpeed);
  theta_ = theta_ + theta_dot_ * kDt;
  ++steps_;
  StepResult& result = result_;
  observe(result.observation);
  result.reward = -cost;
  result.terminal = false;
  result.truncated = steps_ >= kMaxSteps;
  return result;
}

void Pendulum::observe(Vector& out) const {
  out.resize(3);
  out << static_cast<float>(std::cos(theta_)), static_cast<float>(std::sin(theta_)), static_cast<float>(theta_dot_);
}

}  // namespace tla
