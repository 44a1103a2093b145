// Seeded random streams. Every random draw of the stack comes from an Rng owned by one
// component and seeded from (run seed, component name), so that the in-process trainer and
// the node graph draw the same numbers wherever the components run.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <string_view>

namespace tla {

// Mixes the run seed with a component name (FNV-1a of the name, then splitmix64).
std::uint64_t derive_seed(std::uint64_t run_seed, std::string_view component);
// Mixes a stream's seed with an index (splitmix64): one independent stream per episode.
std::uint64_t derive_seed(std::uint64_t stream_seed, std::uint64_t index);

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  Rng(std::uint64_t run_seed, std::string_view component) : engine_(derive_seed(run_seed, component)) {}
  // The stream of one episode of a component: what a policy draws in an episode depends on the
  // run seed, the component and the episode alone, so a node that restarts, or a run resumed
  // from a checkpoint, draws what it would have drawn.
  Rng(std::uint64_t run_seed, std::string_view component, std::uint64_t episode)
      : engine_(derive_seed(derive_seed(run_seed, component), episode)) {}

  std::uint64_t next_u64() { return engine_(); }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  // Uniform integer in [0, n).
  std::uint64_t uniform_int(std::uint64_t n);
  // Standard normal (Box-Muller, no cached second value so the stream is easy to reason about).
  double normal();
  double normal(double mean, double stddev) { return mean + stddev * normal(); }

  // The engine's whole state as text (the standard's stream form), and back; set_state throws
  // InvalidInput on text that is not such a state.
  std::string state() const;
  void set_state(const std::string& text);

 private:
  std::mt19937_64 engine_;
};

// A policy's random stream, begun afresh at each episode from (run seed, component, episode):
// a node that restarts mid-run, or a run resumed from a checkpoint, draws in every episode what
// it would have drawn, with no state to carry over. Training and evaluation episodes keep
// separate streams, so an evaluation run in the middle of a training episode leaves that
// episode's stream where it was.
class EpisodeRng {
 public:
  EpisodeRng(std::uint64_t run_seed, std::string_view component)
      : run_seed_(run_seed), component_(component), train_(0), eval_(0) {}
  // The stream of the episode (reseeded when the episode differs from the lane's last).
  Rng& of(std::uint64_t episode, bool evaluation);

 private:
  struct Lane {
    explicit Lane(std::uint64_t seed) : rng(seed) {}
    bool seeded = false;
    std::uint64_t episode = 0;
    Rng rng;
  };
  std::uint64_t run_seed_;
  std::string component_;
  Lane train_;
  Lane eval_;
};

}  // namespace tla
