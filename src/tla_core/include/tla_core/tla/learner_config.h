// What a learner is built from: which agents learn, their TD3 and gate settings, the rewards
// the transitions are built with, and the replay and update schedule.
#pragma once

#include <cstdint>

#include "tla_core/agents/gate_q.h"
#include "tla_core/agents/td3.h"
#include "tla_core/tla/algorithm.h"
#include "tla_core/tla/transition_builder.h"

namespace tla {

struct LearnerConfig {
  Layers layers;  // which agents learn (and keep a replay buffer)
  // TempoRL: the gate learns repeat lengths 1..gate.choices from the RepetitionBuilder's
  // sub-segments and bootstraps from the fast TD3.
  bool gate_chooses_repeat = false;
  Td3Config td3;
  GateConfig gate;
  RewardConfig rewards;
  int batch_size = 256;
  // Spread each step's updates over two threads (TlaLearner::update). Each phase that runs
  // beside another owns its data and random streams, so the results are the same bit for bit
  // as one after the other.
  bool parallel_updates = true;
  std::size_t replay_capacity = 1000000;
  std::uint64_t start_steps = 1000;
};

}  // namespace tla
