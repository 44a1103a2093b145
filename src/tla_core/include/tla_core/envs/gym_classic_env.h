// What the Gym classic-control envs here share (Pendulum-v1, MountainCarContinuous-v0): their box
// specs, the one step result each step fills, and Gym's own random stream, so that reset(seed)
// starts where Gym 0.21's env seeded with seed starts.
#pragma once

#include <cstdint>
#include <string>

#include "tla_core/common/gym_random_state.h"
#include "tla_core/envs/env.h"

namespace tla {

class GymClassicEnv : public Env {
 public:
  const BoxSpec& observation_spec() const override { return observation_spec_; }
  const BoxSpec& action_spec() const override { return action_spec_; }
  Vector reset(std::uint64_t seed) final {
    rng_ = GymRandomState(seed);
    return reset();
  }
  using Env::reset;
  std::string random_state() const final { return rng_.state(); }
  void set_random_state(const std::string& state) final { rng_.set_state(state); }

 protected:
  BoxSpec observation_spec_;
  BoxSpec action_spec_;
  StepResult result_;
  GymRandomState rng_{0};
  int steps_ = 0;
};

}  // namespace tla
