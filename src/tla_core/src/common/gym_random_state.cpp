#include "tla_core/common/gym_random_state.h"

#include <openssl/evp.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "tla_core/common/engine_state.h"

namespace tla {
namespace {

constexpr int kStateWords = 624;

// Gym's hash_seed: the first 8 bytes of SHA-512 over the seed's decimal text, read as a
// little-endian integer, then split into 32-bit words (low first) for NumPy's seed array.
std::vector<std::uint32_t> gym_seed_words(std::uint64_t seed) {
  const std::string text = std::to_string(seed);
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int digest_size = 0;
  if (EVP_Digest(text.data(), text.size(), digest.data(), &digest_size, EVP_sha512(), nullptr) != 1 ||
      digest_size < 8) {
    throw std::runtime_error("GymRandomState: SHA-512 of the seed failed");
  }
  std::uint64_t hashed = 0;
  for (int i = 7; i >= 0; --i) hashed = (hashed << 8) | digest[i];
  if (hashed == 0) return {0};
  std::vector<std::uint32_t> words;
  for (; hashed > 0; hashed >>= 32) words.push_back(static_cast<std::uint32_t>(hashed & 0xFFFFFFFFu));
  return words;
}

// MT19937's init_by_array, as NumPy's RandomState.seed(array) runs it. std::mt19937 takes the
// resulting state words as they are through its seed-sequence interface.
class InitByArray {
 public:
  using result_type = std::uint32_t;
  explicit InitByArray(const std::vector<std::uint32_t>& key) : key_(key) {}

  template <typename It>
  void generate(It begin, It end) const {
    std::array<std::uint32_t, kStateWords> mt{};
    mt[0] = 19650218u;
    for (int i = 1; i < kStateWords; ++i) {
      mt[i] = 1812433253u * (mt[i - 1] ^ (mt[i - 1] >> 30)) + static_cast<std::uint32_t>(i);
    }
    const int key_length = static_cast<int>(key_.size());
    int i = 1;
    int j = 0;
    for (int k = std::max(kStateWords, key_length); k > 0; --k) {
      mt[i] = (mt[i] ^ ((mt[i - 1] ^ (mt[i - 1] >> 30)) * 1664525u)) + key_[j] + static_cast<std::uint32_t>(j);
      if (++i >= kStateWords) {
        mt[0] = mt[kStateWords - 1];
        i = 1;
      }
      if (++j >= key_length) j = 0;
    }
    for (int k = kStateWords - 1; k > 0; --k) {
      mt[i] = (mt[i] ^ ((mt[i - 1] ^ (mt[i - 1] >> 30)) * 1566083941u)) - static_cast<std::uint32_t>(i);
      if (++i >= kStateWords) {
        mt[0] = mt[kStateWords - 1];
        i = 1;
      }
    }
    mt[0] = 0x80000000u;
    std::copy(mt.begin(), mt.begin() + std::min<std::ptrdiff_t>(end - begin, kStateWords), begin);
  }

 private:
  const std::vector<std::uint32_t>& key_;
};

}  // namespace

GymRandomState::GymRandomState(std::uint64_t seed) {
  const std::vector<std::uint32_t> key = gym_seed_words(seed);
  InitByArray sequence(key);
  engine_.seed(sequence);
}

double GymRandomState::uniform() {
  const std::uint32_t high = engine_() >> 5;
  const std::uint32_t low = engine_() >> 6;
  return (static_cast<double>(high) * 67108864.0 + static_cast<double>(low)) / 9007199254740992.0;
}

// The file is compiled with -ffp-contract=off: a fused multiply-add would round once where
// NumPy rounds twice, and the start states would differ from Gym's in the last bit.
double GymRandomState::uniform(double low, double high) { return low + (high - low) * uniform(); }

std::string GymRandomState::state() const { return engine_state(engine_); }

void GymRandomState::set_state(const std::string& text) { engine_ = engine_from_state<std::mt19937>(text, "mt19937"); }

}  // namespace tla
