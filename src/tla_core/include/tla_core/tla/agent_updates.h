// One training step's updates of the agents that learn (slow TD3, gate, fast TD3), one after the
// other or spread over two threads; both give the same networks bit for bit.
#pragma once

#include "tla_core/agents/gate_q.h"
#include "tla_core/agents/td3.h"
#include "tla_core/common/worker_thread.h"
#include "tla_core/replay/replay_buffer.h"

namespace tla {

struct Td3Update {
  Td3* agent = nullptr;  // nullptr: this TD3 does not update this step
  const TransitionBatch* batch = nullptr;
};

struct AgentUpdates {
  Td3Update slow;
  Td3Update fast;
  GateQ* gate = nullptr;  // nullptr: the gate does not update this step
  const TransitionBatch* gate_batch = nullptr;
  // The TD3 whose target networks the gate's target reads: TLA's slow TD3 (after the slow
  // update), or TempoRL's fast one (before the fast update).
  const Td3* gate_bootstrap = nullptr;
};

// Both run with denormals flushed to zero (common/flush_denormals.h) on every thread they use.

// Slow TD3, gate, fast TD3, in that order.
void run_in_sequence(const AgentUpdates& updates);

// The same operations on two threads (this one and helper, which must be idle): the slow TD3
// (or, without it, the fast one) steps its second critic on the helper, which also runs the
// other TD3 (but for half of its target actions, made here) and TempoRL's repeat network; the
// gate that follows the slow update runs here. Rethrows the first failure of either thread after
// both have stopped.
void run_on_two_threads(const AgentUpdates& updates, WorkerThread& helper);

}  // namespace tla
