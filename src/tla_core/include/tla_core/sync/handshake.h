// The sync-mode handshake between the sim, the policies and the learner, in one place. The sim
// stamps every observation with the weights version its step must act with (expected_version);
// the learner sends a network an update changed only when some policy may act with it at the
// observation the graph waits at (WeightsDemand), stamped with the version through which it
// stays current (ValidThrough); a policy acts once the weights it holds are current for the
// observation's version (HeldWeights). Nothing here knows of ROS: the nodes convert messages
// and call it.
#pragma once

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>

#include "tla_core/common/observation.h"
#include "tla_core/tla/algorithm.h"
#include "tla_core/tla/network_use.h"

namespace tla {

// The weights version the policies use at a training step: the updates done after total_steps
// training steps (one per step from start_steps on).
inline std::uint64_t expected_version(std::uint64_t total_steps, std::uint64_t start_steps) {
  return total_steps > start_steps ? total_steps - start_steps : 0;
}

// Per network the policies act with: the last learner version through which it stays as it is.
struct ValidThrough {
  std::uint64_t slow = 0;
  std::uint64_t fast = 0;
  std::uint64_t gate = 0;
};

// The version through which a network sent at `version` stays current: valid_through, or its own
// version for a sender that does not say (valid_through 0).
inline std::uint64_t current_through(std::uint64_t version, std::uint64_t valid_through) {
  return std::max(version, valid_through);
}

// The weights a policy holds for one network, as far as the handshake is concerned.
struct HeldWeights {
  bool received = false;
  std::uint32_t generation = 0;
  std::uint64_t version = 0;
  std::uint64_t valid_through = 0;  // current_through of the message

  // Weights of another generation (before the run went back to a checkpoint) are current for
  // none of its versions.
  bool ready_for(std::uint32_t wanted_generation, std::uint64_t wanted_version) const {
    return received && wanted_generation == generation && wanted_version <= valid_through;
  }
  // Whether weights sent in (message_generation, message_version) replace these: a newer
  // generation (the learner went back to a checkpoint) replaces any version; an older
  // generation, or an older version of this one, is a stale message.
  bool replaced_by(std::uint32_t message_generation, std::uint64_t message_version) const {
    if (!received || message_generation > generation) return true;
    return message_generation == generation && message_version >= version;
  }
  void hold(std::uint32_t message_generation, std::uint64_t message_version, std::uint64_t message_valid_through) {
    received = true;
    generation = message_generation;
    version = message_version;
    valid_through = current_through(message_version, message_valid_through);
  }
};

// The learner's side: which networks to send for each observation, now or after the update that
// makes the version it asks for. Most steps repeat an action and need none (Pendulum's TLA: a
// window of 6 steps with the fast layer mostly closed).
class WeightsDemand {
 public:
  WeightsDemand(Algorithm algorithm, int slow_period) : algorithm_(algorithm), slow_period_(slow_period) {}

  // A training step's transition was learned: its window's gate is known from now on.
  void learned(std::uint64_t episode, int step, bool gate);
  // The networks to send for obs now, when the learner has made its version; else none, and
  // they are remembered for after_update.
  NetworkUse at_observation(const Observation& obs, std::uint64_t learner_version);
  // After an update to learner_version: the networks the observations that waited for it need.
  NetworkUse after_update(std::uint64_t learner_version);
  // Whether obs's step may act with some network at all.
  NetworkUse used_at(const Observation& obs) const;

  // The graph's observations run at most a few updates ahead of the learner; the farthest wants
  // beyond this many can only come from elsewhere (rostopic pub), and are dropped.
  static constexpr std::size_t kMaxWanted = 4096;

 private:
  // The gate of obs's window, if a transition of that window has told it (training steps only).
  std::optional<bool> window_open(const Observation& obs) const;

  struct StepSeen {
    std::uint64_t episode = 0;
    int step = 0;
    bool gate = false;
  };
  Algorithm algorithm_;
  int slow_period_;
  std::optional<StepSeen> last_step_;
  std::map<std::uint64_t, NetworkUse> wanted_;  // by weights version, for versions still to come
};

}  // namespace tla
