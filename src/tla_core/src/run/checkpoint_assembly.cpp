#include "tla_core/run/checkpoint_assembly.h"

namespace tla {

void CheckpointAssembly::resumed_at(std::uint64_t step) {
  pending_.reset();
  sim_parts_.clear();
  if (step > 0) schedule_.taken(step);
}

void CheckpointAssembly::learned(const StepRecord& record) {
  if (pending_ || !(record.terminal || record.truncated)) return;
  const std::uint64_t next_episode_starts_at = record.total_step + 1;
  if (!schedule_.due_at(next_episode_starts_at) || next_episode_starts_at >= run_steps_) return;
  pending_ = next_episode_starts_at;
}

void CheckpointAssembly::add_sim_part(std::uint64_t step, std::uint64_t episodes, std::string state) {
  if (pending_ && step < *pending_) return;  // of a checkpoint written already
  sim_parts_[step] = SimPart{episodes, std::move(state)};
  // The sim sends a part again only after a stall; anything far ahead comes from elsewhere.
  while (sim_parts_.size() > 4) sim_parts_.erase(std::prev(sim_parts_.end()));
}

std::optional<CheckpointAssembly::Complete> CheckpointAssembly::complete(std::uint64_t episodes_recorded) const {
  if (!pending_) return std::nullopt;
  const auto part = sim_parts_.find(*pending_);
  if (part == sim_parts_.end() || episodes_recorded < part->second.episodes) return std::nullopt;
  return Complete{*pending_, part->second.state};
}

void CheckpointAssembly::written() {
  if (!pending_) return;
  schedule_.taken(*pending_);
  sim_parts_.erase(sim_parts_.begin(), sim_parts_.upper_bound(*pending_));
  pending_.reset();
}

std::string CheckpointAssembly::missing(std::uint64_t episodes_recorded) const {
  if (!pending_) return "";
  const auto part = sim_parts_.find(*pending_);
  if (part == sim_parts_.end()) return "the sim's part of the checkpoint at " + std::to_string(*pending_) + " steps";
  if (episodes_recorded < part->second.episodes) {
    return "the episodes before the checkpoint at " + std::to_string(*pending_) + " steps (" +
           std::to_string(episodes_recorded) + " of " + std::to_string(part->second.episodes) + " recorded)";
  }
  return "";
}

}  // namespace tla
