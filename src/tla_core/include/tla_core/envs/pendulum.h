// Pendulum-v1: swing a frictionless pendulum up and keep it upright (Gym classic control).
#pragma once

#include "tla_core/envs/gym_classic_env.h"

namespace tla {

class Pendulum final : public GymClassicEnv {
 public:
  static constexpr double kMaxSpeed = 8.0;
  static constexpr double kMaxTorque = 2.0;
  static constexpr double kDt = 0.05;
  static constexpr double kGravity = 10.0;
  static constexpr double kMass = 1.0;
  static constexpr double kLength = 1.0;
  static constexpr int kMaxSteps = 200;

  // The env's dynamics and cost as pure functions, shared with the planners that model it.
  struct State {
    double theta;
    double theta_dot;
  };
  // The state one step on under `torque` (clipped to the torque bound).
  static State next_state(const State& state, double torque);
  // The step's cost (the negated reward) at `state` under `torque` (clipped).
  static double cost(const State& state, double torque);

  Pendulum();
  std::string name() const override { return "Pendulum-v1"; }
  int max_episode_steps() const override { return kMaxSteps; }
  double dt() const override { return kDt; }
  using GymClassicEnv::reset;
  Vector reset() override;
  const StepResult& step(const Vector& action) override;
  // One joint, "hinge": the angle from upright (not wrapped) and its rate.
  std::vector<JointReading> joints() const override { return {{"hinge", theta_, theta_dot_}}; }

  // For tests: place the pendulum in a known state.
  void set_state(double theta, double theta_dot);
  double theta() const { return theta_; }
  double theta_dot() const { return theta_dot_; }

 private:
  void observe(Vector& out) const;

  double theta_ = 0.0;
  double theta_dot_ = 0.0;
};

}  // namespace tla
