// MountainCarContinuous-v0: drive an underpowered car up the right hill (Gym classic control).
// Reaching the flag (x >= 0.45 with v >= 0) is terminal and pays +100; each step costs 0.1·a².
#pragma once

#include "tla_core/envs/gym_classic_env.h"

namespace tla {

class MountainCar final : public GymClassicEnv {
 public:
  static constexpr double kMinPosition = -1.2;
  static constexpr double kMaxPosition = 0.6;
  static constexpr double kMaxSpeed = 0.07;
  static constexpr double kGoalPosition = 0.45;
  static constexpr double kGoalVelocity = 0.0;
  static constexpr double kPower = 0.0015;
  static constexpr int kMaxSteps = 999;

  MountainCar();
  std::string name() const override { return "MountainCarContinuous-v0"; }
  int max_episode_steps() const override { return kMaxSteps; }
  // Gym's MountainCar has no physical time step; one step is one unit of simulated time.
  double dt() const override { return 1.0; }
  using GymClassicEnv::reset;
  Vector reset() override;
  const StepResult& step(const Vector& action) override;
  // One joint, "car": its position along the valley and its velocity.
  std::vector<JointReading> joints() const override { return {{"car", position_, velocity_}}; }

  // For tests: place the car in a known state.
  void set_state(double position, double velocity);
  double position() const { return position_; }
  double velocity() const { return velocity_; }

 private:
  void observe(Vector& out) const;

  double position_ = 0.0;
  double velocity_ = 0.0;
};

}  // namespace tla
