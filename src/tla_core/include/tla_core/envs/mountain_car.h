// MountainCarContinuous-v0: drive an underpowered car up the right hill (Gym classic control).
// Reaching the flag (x >= 0.45 with v >= 0) is terminal and pays +100; each step costs 0.1·a².
#pragma once

#include "tla_core/common/gym_random_state.h"
#include "tla_core/envs/env.h"

namespace tla {

class MountainCar final : public Env {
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
  const BoxSpec& observation_spec() const override { return observation_spec_; }
  const BoxSpec& action_spec() const override { return action_spec_; }
  int max_episode_steps() const override { return kMaxSteps; }
  // Gym's MountainCar has no physical time step; one step is one unit of simulated time.
  double dt() const override { return 1.0; }
  Vector reset(std::uint64_t seed) override;
  Vector reset() override;
  std::string random_state() const override { return rng_.state(); }
  void set_random_state(const std::string& state) override { rng_.set_state(state); }
  const StepResult& step(const Vector& action) override;

  // For tests: place the car in a known state.
  void set_state(double position, double velocity);
  double position() const { return position_; }
  double velocity() const { return velocity_; }

 private:
  void observe(Vector& out) const;

  BoxSpec observation_spec_;
  BoxSpec action_spec_;
  StepResult result_;
  // Gym's stream, so that reset(seed) starts where Gym 0.21's env seeded with seed starts.
  GymRandomState rng_{0};
  double position_ = 0.0;
  double velocity_ = 0.0;
  int steps_ = 0;
};

}  // namespace tla
