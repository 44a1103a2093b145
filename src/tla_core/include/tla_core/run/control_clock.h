// The asynchronous mode's fixed-rate clock: a tick every period of wall time. A step that is not
// ready by its tick misses its deadline; the schedule then starts again from now, so a late step
// is never followed by a burst of steps catching up.
#pragma once

#include <chrono>
#include <cstdint>

namespace tla {

class ControlClock {
 public:
  using Clock = std::chrono::steady_clock;
  // control_rate: ticks per second of env time; time_scale: env seconds per wall second. Throws
  // InvalidInput naming either unless it is finite and > 0.
  ControlClock(double control_rate, double time_scale);

  // Waits for the next tick. Returns false, without waiting, when the tick has passed already
  // (a missed deadline).
  bool wait_for_tick();
  double period_seconds() const { return std::chrono::duration<double>(period_).count(); }
  std::uint64_t missed() const { return missed_; }

 private:
  Clock::duration period_;
  Clock::time_point next_;
  bool started_ = false;
  std::uint64_t missed_ = 0;
};

}  // namespace tla
