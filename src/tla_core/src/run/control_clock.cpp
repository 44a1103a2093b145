#include "tla_core/run/control_clock.h"

#include <cmath>
#include <string>
#include <thread>

#include "tla_core/common/error.h"

namespace tla {

namespace {

double positive(double value, const char* name) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw InvalidInput(std::string(name) + ": expected a number > 0, got " + std::to_string(value));
  }
  return value;
}

}  // namespace

ControlClock::ControlClock(double control_rate, double time_scale)
    : period_(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
          1.0 / (positive(control_rate, "control_rate") * positive(time_scale, "time_scale"))))) {}

bool ControlClock::wait_for_tick() {
  const Clock::time_point now = Clock::now();
  if (!started_) {
    started_ = true;
    next_ = now + period_;
    return true;
  }
  if (now > next_) {
    ++missed_;
    next_ = now + period_;
    return false;
  }
  std::this_thread::sleep_until(next_);
  next_ += period_;
  return true;
}

}  // namespace tla
