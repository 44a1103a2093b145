// A learner's counts and losses, and the log text of where a span of a run's time went.
#pragma once

#include <cstdint>
#include <string>

#include "tla_core/agents/td3.h"

namespace tla {

class ArchiveReader;
class ArchiveWriter;

struct LearnerStats {
  std::uint64_t transitions = 0;
  std::uint64_t updates = 0;
  std::uint64_t rejected = 0;
  Td3Losses slow;
  Td3Losses fast;
  float gate_loss = 0.0f;
  // Wall time spent in the updates, summed: with a run's wall time it tells the learning from
  // everything around it.
  double update_seconds = 0.0;

  void save(ArchiveWriter& out) const;
  void restore(ArchiveReader& in);
};

// Where a span of a run went, for the logs: "21.25 ms per step: updates 20.18 ms each, the rest
// 1.07 ms per step". The span runs from the learner's stats `since` (default: the run's start)
// to `now`, over wall_seconds.
std::string format_step_time(const LearnerStats& now, double wall_seconds, const LearnerStats& since = {});

}  // namespace tla
