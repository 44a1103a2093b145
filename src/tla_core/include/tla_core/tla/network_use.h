// Which networks the policies may act with at an observation, as far as the learner can tell:
// the learner sends a network an update changed when some policy may act with it at the
// observation the graph waits at, not after every update (tla_ros's learner node).
#pragma once

#include <optional>

#include "tla_core/common/observation.h"
#include "tla_core/tla/algorithm.h"

namespace tla {

struct NetworkUse {
  bool slow = false;
  bool gate = false;
  bool fast = false;
  bool any() const { return slow || gate || fast; }
  NetworkUse& operator|=(const NetworkUse& other);
};

// window_open: whether the gate opened the window obs's step is in, if the learner knows (from a
// transition of an earlier step of that window); std::nullopt counts as open. At a window
// start the slow policy and the gate act, and the gate may open the fast layer; inside a window
// only an open fast layer acts. TempoRL's windows are as long as its gate chooses, so for it
// every layer counts at every step. Nothing acts on a warm-up observation (the policies act at
// random) or on one marked act = false.
NetworkUse networks_used_at(Algorithm algorithm, int slow_period, const Observation& obs,
                            std::optional<bool> window_open);

}  // namespace tla
