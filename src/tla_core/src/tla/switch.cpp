#include "tla_core/tla/switch.h"

#include <string>

#include "tla_core/common/error.h"

namespace tla {

TlaSwitch::TlaSwitch(int slow_period, MacCosts costs, bool chosen_lengths)
    : slow_period_(slow_period), costs_(costs), chosen_lengths_(chosen_lengths) {
  if (slow_period < 1) throw InvalidInput("slow_period: expected >= 1, got " + std::to_string(slow_period));
}

bool TlaSwitch::window_due(const Observation& obs) const {
  return chosen_lengths_ ? !has_window(obs) : is_window_start(obs.step, slow_period_);
}

void TlaSwitch::begin_window(const Observation& obs, const Vector& slow_action, bool open) {
  begin_window(obs, slow_action, open, slow_period_);
}

void TlaSwitch::begin_window(const Observation& obs, const Vector& slow_action, bool open, int length) {
  if (length < 1 || (!chosen_lengths_ && length != slow_period_)) {
    throw InvalidInput("window length: expected " +
                       (chosen_lengths_ ? std::string(">= 1") : std::to_string(slow_period_)) + ", got " +
                       std::to_string(length));
  }
  Lane& l = lane(obs);
  if (obs.step == 0 || l.episode != obs.episode) {
    l = Lane();
    l.episode = obs.episode;
  }
  l.has_window = true;
  l.window_step = obs.step;
  l.window_length = length;
  l.slow_action = slow_action;
  l.open = open;
}

bool TlaSwitch::has_window(const Observation& obs) const {
  const Lane& l = lane(obs);
  return l.has_window && l.episode == obs.episode && obs.step >= l.window_step &&
         obs.step < l.window_step + l.window_length;
}

bool TlaSwitch::fast_active(const Observation& obs) const { return has_window(obs) && lane(obs).open; }

ExecutedAction TlaSwitch::execute(const Observation& obs, const Vector* fast_action) {
  if (!has_window(obs)) {
    throw InvalidInput("step: no slow window covers episode " + std::to_string(obs.episode) + " step " +
                       std::to_string(obs.step));
  }
  Lane& l = lane(obs);
  if (l.open && fast_action == nullptr) throw InvalidInput("fast_action: required while the gate is open");
  ExecutedAction executed;
  executed.episode = obs.episode;
  executed.step = obs.step;
  executed.window_start = obs.step == l.window_step;
  executed.fast = l.open;
  executed.action = l.open ? *fast_action : l.slow_action;
  if (executed.window_start) executed.macs += costs_.window_start;
  if (l.open) executed.macs += costs_.fast_step;
  // One decision per window the held action is kept for; one per step the fast policy acts.
  executed.decision = l.open || executed.window_start;
  executed.repeat = l.open ? 1 : (executed.window_start ? l.window_length : 0);
  l.counts.add(executed);

  if (obs.mode != ActMode::kEval) {
    StepRecord record;
    record.episode = obs.episode;
    record.step = obs.step;
    record.total_step = obs.total_steps;
    record.window_start = executed.window_start;
    record.state = obs.state;
    record.slow_action = l.slow_action;
    if (l.open) record.fast_action = *fast_action;
    record.gate = l.open;
    record.action = executed.action;
    l.pending = std::move(record);
  }
  return executed;
}

std::optional<StepRecord> TlaSwitch::complete(const Observation& next) {
  Lane& l = lane(next);
  if (next.mode == ActMode::kEval || !l.pending) return std::nullopt;
  if (l.pending->episode != next.episode || l.pending->step + 1 != next.step) return std::nullopt;
  StepRecord record = std::move(*l.pending);
  l.pending.reset();
  record.reward = next.reward;
  record.next_state = next.state;
  record.terminal = next.terminal;
  record.truncated = next.truncated;
  return record;
}

EpisodeCounts TlaSwitch::counts(const Observation& obs) const { return lane(obs).counts; }

}  // namespace tla
