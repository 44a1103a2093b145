// The environment interface every task implements (Gym semantics: a terminal state ends the
// episode without bootstrapping; reaching the time limit is a truncation and bootstraps).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tla_core/common/types.h"

namespace tla {

struct BoxSpec {
  Vector low;
  Vector high;
  int size() const { return static_cast<int>(low.size()); }
};

// One joint as a robot's sensor_msgs/JointState would report it (the sim's robot mode, whose
// controller rebuilds the observation from these with an observation adapter).
struct JointReading {
  std::string name;
  double position = 0.0;
  double velocity = 0.0;
};

struct StepResult {
  Vector observation;
  double reward = 0.0;
  bool terminal = false;
  bool truncated = false;
};

class Env {
 public:
  virtual ~Env() = default;
  virtual std::string name() const = 0;
  virtual const BoxSpec& observation_spec() const = 0;
  virtual const BoxSpec& action_spec() const = 0;
  virtual int max_episode_steps() const = 0;
  virtual double dt() const = 0;
  // Number of discrete actions (the action is then one value, the action's index); 0 for a
  // continuous action space.
  virtual int discrete_actions() const { return 0; }
  // Number of discrete states (tabular agents index them with state_index); 0 if continuous.
  virtual int discrete_states() const { return 0; }
  // The index in [0, discrete_states()) of an observation; throws InvalidInput if the
  // observation is not one of the env's states (or the env has no discrete states).
  virtual int state_index(const Vector& observation) const;
  // Reseeds the env's own random stream, then resets.
  virtual Vector reset(std::uint64_t seed) = 0;
  // Resets, continuing the env's random stream.
  virtual Vector reset() = 0;
  // The env's random stream as text, and back: with it a checkpoint taken between episodes
  // resets a new env to the very start the old one would have reached. Empty for an env that
  // draws nothing. set_random_state throws InvalidInput on text that is not such a state.
  virtual std::string random_state() const = 0;
  virtual void set_random_state(const std::string& state) = 0;
  // Throws InvalidInput for an action of the wrong size or with non-finite entries. The result
  // lives in the env and is overwritten by the next step: stepping allocates nothing.
  virtual const StepResult& step(const Vector& action) = 0;
  // The env's current state as a robot's joints; empty for an env with no such reading (the
  // gridworlds, LunarLander).
  virtual std::vector<JointReading> joints() const { return {}; }
};

// Checks an action against a spec; throws InvalidInput naming what is wrong.
void validate_action(const Vector& action, const BoxSpec& spec);

}  // namespace tla
