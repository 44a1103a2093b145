#include "tla_core/tla/agent_updates.h"

#include <exception>

#include "tla_core/common/flush_denormals.h"
#include "tla_core/common/handoff.h"

namespace tla {
namespace {

void update_gate(const AgentUpdates& u) { u.gate->update(*u.gate_batch, *u.gate_bootstrap); }

// The gate reads the fast TD3's targets before the fast update moves them.
bool gate_before_fast(const AgentUpdates& u) {
  return u.gate != nullptr && u.fast.agent != nullptr && u.gate_bootstrap == u.fast.agent;
}

bool abandoned(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const Handoff::Abandoned&) {
    return true;
  } catch (...) {
    return false;
  }
}

}  // namespace

void run_in_sequence(const AgentUpdates& u) {
  const FlushDenormals flush;
  if (u.slow.agent != nullptr) u.slow.agent->update(*u.slow.batch);
  if (u.gate != nullptr) update_gate(u);  // after the slow update, before the fast one
  if (u.fast.agent != nullptr) u.fast.agent->update(*u.fast.batch);
}

void run_on_two_threads(const AgentUpdates& u, WorkerThread& helper) {
  const Td3Update split = u.slow.agent != nullptr ? u.slow : u.fast;
  if (split.agent == nullptr) return run_in_sequence(u);
  const FlushDenormals flush;  // and on the helper, below: the same arithmetic on both threads
  // The other TD3 when both update (then the split one is the slow one).
  const Td3Update other = u.slow.agent != nullptr ? u.fast : Td3Update{};
  const bool gate_first = gate_before_fast(u);
  const bool gate_last = u.gate != nullptr && !gate_first;  // e.g. reads the slow targets after they moved

  // The work comes in products of about equal cost, and each step has an odd count of them, so
  // this thread takes half of the other TD3's first product to even the two threads out.
  Matrix other_actions;
  if (other.agent != nullptr) other_actions.resize(other.agent->action_dim(), other.batch->next_state.cols());
  Handoff other_half_ready;  // this thread's half of the other TD3's target actions is done
  Handoff target_ready;      // split's begin_update is done: its second critic may step
  Handoff helper_done;       // split's second critic (and the gate before it) have stepped
  std::exception_ptr helper_error;
  helper.start([&] {
    const FlushDenormals helper_flush;
    try {
      if (gate_first) update_gate(u);
      if (other.agent != nullptr) {
        other.agent->target_actions(*other.batch, 1, other_actions);
        other_half_ready.wait();
        other.agent->begin_update(*other.batch, other_actions);
        other.agent->update_critic(0);  // while split's target, one half product longer, is made
      }
      target_ready.wait();
      split.agent->update_critic(1);
      helper_done.done();
      if (other.agent != nullptr) {
        other.agent->update_critic(1);
        other.agent->update_actor();
        other.agent->end_update();
      }
    } catch (...) {
      helper_error = std::current_exception();
      helper_done.failed();
    }
  });
  std::exception_ptr own_error;
  try {
    if (other.agent != nullptr) {
      other.agent->target_actions(*other.batch, 0, other_actions);
      other_half_ready.done();
    }
    split.agent->begin_update(*split.batch);
    target_ready.done();
    split.agent->update_critic(0);
    split.agent->update_actor();
    // The gate reads no network the helper steps; when split's end_update leaves the targets the
    // gate reads where they are, the gate need not wait for the helper.
    const bool gate_early = gate_last && (u.gate_bootstrap != split.agent || !split.agent->update_moves_targets());
    if (gate_early) update_gate(u);
    helper_done.wait();
    split.agent->end_update();
    if (gate_last && !gate_early) update_gate(u);
  } catch (...) {
    own_error = std::current_exception();
    other_half_ready.failed();
    target_ready.failed();
  }
  helper.wait();  // the task reads this frame's locals
  // The thread that failed first has the error worth reporting; the other only stopped waiting.
  if (own_error && !abandoned(own_error)) std::rethrow_exception(own_error);
  if (helper_error) std::rethrow_exception(helper_error);
}

}  // namespace tla
