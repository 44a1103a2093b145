#include "tla_core/common/rng.h"

#include <cmath>

#include "tla_core/common/engine_state.h"

namespace tla {

std::uint64_t derive_seed(std::uint64_t run_seed, std::string_view component) {
  std::uint64_t hash = 1469598103934665603ULL;
  for (const char c : component) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  std::uint64_t z = run_seed * 0x9E3779B97F4A7C15ULL + hash;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::uint64_t derive_seed(std::uint64_t stream_seed, std::uint64_t index) {
  std::uint64_t z = stream_seed + (index + 1) * 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

Rng& EpisodeRng::of(std::uint64_t episode, bool evaluation) {
  Lane& lane = evaluation ? eval_ : train_;
  if (!lane.seeded || lane.episode != episode) {
    lane.rng = Rng(run_seed_, component_, episode);
    lane.episode = episode;
    lane.seeded = true;
  }
  return lane.rng;
}

std::string Rng::state() const { return engine_state(engine_); }

void Rng::set_state(const std::string& text) { engine_ = engine_from_state<std::mt19937_64>(text, "mt19937_64"); }

std::uint64_t Rng::uniform_int(std::uint64_t n) {
  // Rejection sampling keeps the draw unbiased for any n.
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t x = engine_();
  while (x >= limit) x = engine_();
  return x % n;
}

double Rng::normal() {
  double u1 = uniform();
  while (u1 <= 0.0) u1 = uniform();
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace tla
