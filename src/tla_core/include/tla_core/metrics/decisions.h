// The decision count of an episode, kept in one place for the switch (which publishes it with
// every gate state) and the episode metrics: a decision for each window whose held action is
// kept, one for each step the fast policy acts; and the slow and fast steps behind them.
#pragma once

#include "tla_core/common/observation.h"

namespace tla {

struct EpisodeCounts {
  int decisions = 0;
  int slow_steps = 0;  // window starts: the slow policy (and the gate) ran
  int fast_steps = 0;  // steps the fast policy's action was executed

  void add(const ExecutedAction& executed) {
    decisions += executed.decision ? 1 : 0;
    slow_steps += executed.window_start ? 1 : 0;
    fast_steps += executed.fast ? 1 : 0;
  }
};

}  // namespace tla
