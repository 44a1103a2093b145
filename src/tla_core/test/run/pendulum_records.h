// Test support for the learner's tests: Pendulum-shaped step records (3 state values, 1 action)
// in episodes of 5 steps whose last step is truncated.
#pragma once

#include <cstdint>

#include "tla_core/common/observation.h"

namespace tla {

// The record of training step `total`; every step starts a window.
inline StepRecord pendulum_record(std::uint64_t total) {
  StepRecord r;
  r.episode = total / 5;
  r.step = static_cast<int>(total % 5);
  r.total_step = total;
  r.window_start = true;
  r.state = Vector::Constant(3, 0.1f * static_cast<float>(r.step));
  r.slow_action = Vector::Constant(1, 0.5f);
  r.action = r.slow_action;
  r.next_state = Vector::Constant(3, 0.1f * static_cast<float>(r.step + 1));
  r.reward = -1.0;
  r.truncated = r.step == 4;
  return r;
}

}  // namespace tla
