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

Pendulum::State Pendulum::next_state(const State& state, double torque) {
  const double u = std::clamp(torque, -kMaxTorque, kMaxTorque);
  const double accel = 3.0 * kGravity / (2.0 * kLength) * std::sin(state.theta) + 3.0 / (kMass * kLength * kLength) * u;
  const double theta_dot = std::clamp(state.theta_dot + accel * kDt, -kMaxSpeed, kMaxSpeed);
  return {state.theta + theta_dot * kDt, theta_dot};
}

double Pendulum::cost(const State& state, double torque) {
  const double u = std::clamp(torque, -kMaxTorque, kMaxTorque);
  return std::pow(angle_normalize(state.theta), 2) + 0.1 * state.theta_dot * state.theta_dot + 0.001 * u * u;
}

Pendulum::Pendulum() {
  observation_spec_.low = Vector(3);
  observation_spec_.low << -1.0f, -1.0f, static_cast<float>(-kMaxSpeed);
  observation_spec_.high = -observation_spec_.low;
  action_spec_.low = Vector::Constant(1, static_cast<float>(-kMaxTorque));
  action_spec_.high = Vector::Constant(1, static_cast<float>(kMaxTorque));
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
  const double torque = static_cast<double>(action[0]);
  const State now{theta_, theta_dot_};
  const double step_cost = cost(now, torque);
  const State next = next_state(now, torque);
  theta_ = next.theta;
  theta_dot_ = next.theta_dot;
  ++steps_;
  StepResult& result = result_;
  observe(result.observation);
  result.reward = -step_cost;
  result.terminal = false;
  result.truncated = steps_ >= kMaxSteps;
  return result;
}

void Pendulum::observe(Vector& out) const {
  out.resize(3);
  out << static_cast<float>(std::cos(theta_)), static_cast<float>(std::sin(theta_)), static_cast<float>(theta_dot_);
}

}  // namespace tla
