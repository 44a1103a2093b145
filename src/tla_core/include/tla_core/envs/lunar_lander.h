// LunarLanderContinuous-v2 on Box2D: land between the flags. A main engine (a0 > 0) and side
// engines (|a1| > 0.5) push the lander; the reward is the change of a shaping potential
// (distance, speed, tilt, leg contacts) minus fuel; crashing or leaving the screen is terminal
// at -100, coming to rest is terminal at +100. The engines' exhaust particles of the original are
// decoration (they collide only with the terrain) and are not simulated.
#pragma once

#include <array>
#include <memory>
#include <optional>

#include "tla_core/common/rng.h"
#include "tla_core/envs/env.h"

class b2World;
class b2Body;

namespace tla {

// The reward that ends an episode, as Gym's LunarLander orders its checks: a crash (the body
// touched the ground) or leaving the screen (|x| >= 1) gives -100, then coming to rest gives +100,
// so a step that does both gives +100. None while the episode goes on.
std::optional<double> terminal_reward(bool crashed, double x, bool awake);

class LunarLander final : public Env {
 public:
  static constexpr double kFps = 50.0;
  static constexpr double kScale = 30.0;
  static constexpr double kWidth = 600.0 / kScale;
  static constexpr double kHeight = 400.0 / kScale;
  static constexpr int kChunks = 11;
  static constexpr int kMaxSteps = 1000;

  LunarLander();
  ~LunarLander() override;
  LunarLander(const LunarLander&) = delete;
  LunarLander& operator=(const LunarLander&) = delete;

  std::string name() const override { return "LunarLanderContinuous-v2"; }
  const BoxSpec& observation_spec() const override { return observation_spec_; }
  const BoxSpec& action_spec() const override { return action_spec_; }
  int max_episode_steps() const override { return kMaxSteps; }
  double dt() const override { return 1.0 / kFps; }
  Vector reset(std::uint64_t seed) override;
  Vector reset() override;
  std::string random_state() const override { return rng_.state(); }
  void set_random_state(const std::string& state) override { rng_.set_state(state); }
  const StepResult& step(const Vector& action) override;

  // For tests.
  double helipad_y() const { return helipad_y_; }
  const std::array<double, kChunks>& terrain_heights() const { return smooth_y_; }
  b2Body* lander() const { return lander_; }
  b2Body* leg(int index) const { return legs_[index]; }
  bool leg_contact(int leg) const;

  class ContactListener;

 private:
  void build_world();
  void observe(Vector& out) const;
  double shaping(const Vector& state) const;

  BoxSpec observation_spec_;
  BoxSpec action_spec_;
  StepResult result_;
  Rng rng_{0};
  std::unique_ptr<ContactListener> contacts_;
  std::unique_ptr<b2World> world_;
  b2Body* lander_ = nullptr;
  std::array<b2Body*, 2> legs_{};
  std::array<double, kChunks> smooth_y_{};
  double helipad_y_ = 0.0;
  double prev_shaping_ = 0.0;
  int steps_ = 0;
};

}  // namespace tla
