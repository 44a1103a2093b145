#include "tla_core/tla/transition_builder.h"

#include "tla_core/tla/switch.h"

namespace tla {

TransitionBuilder::TransitionBuilder(RewardConfig config) : config_(config) {}

void TransitionBuilder::flush(const Vector& next_state, bool done, BuiltTransitions& out) {
  if (!window_.active) return;
  LearningTransition slow;
  slow.state = window_.state;
  slow.action = (window_.open && config_.zero_slow_action_when_fast)
                    ? Vector::Zero(window_.slow_action.size())
                    : window_.slow_action;
  slow.next_state = next_state;
  slow.reward = static_cast<float>(window_.reward);
  slow.done = done;
  LearningTransition gate = slow;
  if (!config_.zero_slow_action_in_gate) gate.action = window_.slow_action;  // the one the gate saw
  gate.choice = window_.open ? 1 : 0;
  out.slow.push_back(std::move(slow));
  out.gate.push_back(std::move(gate));
  window_.active = false;
}

BuiltTransitions TransitionBuilder::add(const StepRecord& record) {
  BuiltTransitions out;
  if (record.step == 0) window_.active = false;
  if (is_window_start(record.step, config_.slow_period)) {
    flush(record.state, false, out);
    window_.active = true;
    window_.state = record.state;
    window_.slow_action = record.slow_action;
    window_.open = record.gate;
    const double energy = record.gate ? -config_.energy_penalty * config_.slow_period : 0.0;
    window_.reward = energy;
  }
  double penalty = 0.0;
  if (record.gate) {
    const double mean_abs = static_cast<double>((record.action - record.slow_action).cwiseAbs().mean());
    penalty = config_.consistency_penalty * mean_abs / config_.max_action;
  }
  const double shaped = record.reward - penalty;
  window_.reward += shaped;

  out.fast.state = record.state;
  out.fast.action = record.action;
  out.fast.next_state = record.next_state;
  out.fast.reward = static_cast<float>(shaped);
  out.fast.done = record.terminal;

  if (record.terminal || record.truncated) flush(record.next_state, record.terminal, out);
  return out;
}

}  // namespace tla
