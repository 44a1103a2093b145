#include "tla_core/run/clocked_sim.h"

#include <utility>
#include <variant>

#include "tla_core/envs/env.h"

namespace tla {

bool ClockedSim::offer(const ExecutedAction& action) {
  validate_action(action.action, driver_.train_env().action_spec());
  const Observation& current = driver_.current();
  if (driver_.finished() || !current.act || action.episode != current.episode || action.step != current.step) {
    ++late_actions_;
    return false;
  }
  offered_ = action;
  return true;
}

ClockedSim::Tick ClockedSim::tick() {
  Tick out;
  const Observation& current = driver_.current();
  if (driver_.finished() || !current.act) return out;
  ExecutedAction action;
  if (offered_) {
    action = std::move(*offered_);
    offered_.reset();
  } else {
    // A held action repeats: no decision, no MACs.
    action.episode = current.episode;
    action.step = current.step;
    const auto last = last_executed_.find(current.episode);
    action.action = last != last_executed_.end() ? last->second
                                                 : Vector::Zero(driver_.train_env().action_spec().size());
    out.held_action = action.action;
    ++deadline_misses_;
    ++episode_misses_[current.episode];
  }
  last_executed_[action.episode] = action.action;
  out.events = driver_.on_action(action);
  for (SimEvent& event : out.events) {
    auto* summary = std::get_if<EpisodeSummary>(&event);
    if (summary == nullptr) continue;
    const auto misses = episode_misses_.find(summary->episode);
    if (misses != episode_misses_.end()) {
      summary->deadline_misses = misses->second;
      episode_misses_.erase(misses);
    }
    last_executed_.erase(summary->episode);
  }
  return out;
}

}  // namespace tla
