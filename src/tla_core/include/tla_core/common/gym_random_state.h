// The random stream of a Gym 0.21 environment seeded with env.seed(seed): NumPy's legacy
// RandomState (MT19937) seeded through Gym's seed hash. The classic-control envs whose dynamics
// we reproduce from Gym's formulas draw their start states from it, so that an env reset with
// seed s starts where the authors' Gym 0.21 env seeded with s started. That makes the reference
// protocol's evaluation (env seeded seed+100) run on the very start states the paper's numbers
// were measured on, rather than on another sample of the same distribution.
#pragma once

#include <cstdint>
#include <random>
#include <string>

namespace tla {

class GymRandomState {
 public:
  explicit GymRandomState(std::uint64_t seed);

  // NumPy's random_sample(): 53 bits from two 32-bit draws, uniform in [0, 1).
  double uniform();
  // NumPy's uniform(low, high): low + (high - low) * random_sample(), rounded as NumPy rounds it.
  double uniform(double low, double high);
  // The engine's state as text, and back (InvalidInput on text that is not one).
  std::string state() const;
  void set_state(const std::string& text);

 private:
  std::mt19937 engine_;
};

}  // namespace tla
