// Seeded random streams. Every random draw of the stack comes from an Rng owned by one
// component and seeded from (run seed, component name), so that the in-process trainer and
// the node graph draw the same numbers wherever the components run.
#pragma once

#include <cstdint>
#include <random>
#include <string_view>

namespace tla {

// Mixes the run seed with a component name (FNV-1a of the name, then splitmix64).
std::uint64_t derive_seed(std::uint64_t run_seed, std::string_view component);

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  Rng(std::uint64_t run_seed, std::string_view component) : engine_(derive_seed(run_seed, component)) {}

  std::uint64_t next_u64() { return engine_(); }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  // Uniform integer in [0, n).
  std::uint64_t uniform_int(std::uint64_t n);
  // Standard normal (Box-Muller, no cached second value so the stream is easy to reason about).
  double normal();
  double normal(double mean, double stddev) { return mean + stddev * normal(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace tla
