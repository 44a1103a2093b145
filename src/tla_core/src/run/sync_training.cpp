#include "tla_core/run/sync_training.h"

#include <utility>

#include "tla_core/run/run_journal.h"
#include "tla_core/run/train_config.h"
#include "tla_core/tla/learner.h"

namespace tla {

SyncTraining::SyncTraining(TrainingContext context)
    : context_(std::move(context)),
      assembly_(context_.config.checkpoint_period(), context_.config.steps),
      demand_(context_.config.algo, context_.config.slow_period) {}

void SyncTraining::resumed_at(std::uint64_t step) {
  assembly_.resumed_at(step);
  checkpoint_step_ = step;
}

Input SyncTraining::add_transition(const StepRecord& record, std::uint64_t gate_version) {
  Learner& learner = context_.learner;
  // Training step t's transition is the t-th: one below the count learned is a repeat.
  if (record.total_step < learner.stats().transitions) return Input::kDuplicate;
  if (assembly_.holds(record.total_step)) {
    held_.push_back(Held{record, gate_version});
    return Input::kUsed;
  }
  try {
    learn(record, gate_version);
  } catch (const std::exception& e) {
    learner.count_rejected();
    context_.events.error("rejected transition (episode " + std::to_string(record.episode) + " step " +
                          std::to_string(record.step) + " total_step " + std::to_string(record.total_step) +
                          "): " + e.what());
    return Input::kRejected;
  }
  return Input::kUsed;
}

void SyncTraining::learn(const StepRecord& record, std::uint64_t gate_version) {
  Learner& learner = context_.learner;
  const std::uint64_t before = learner.version();
  learner.observe(record);
  last_gate_version_ = gate_version;
  demand_.learned(record.episode, record.step, record.gate);
  // The observations that arrived before the update they wait for.
  if (learner.version() != before) {
    const NetworkUse wanted = demand_.after_update(learner.version());
    if (wanted.any()) context_.events.send_weights(wanted);
  }
  // Also during the warm-up, which updates nothing: the checkpoint's other parts may be in.
  assembly_.learned(record);
  try_checkpoint();
}

NetworkUse SyncTraining::wanted(const Observation& obs) {
  return demand_.at_observation(obs, context_.learner.version());
}

void SyncTraining::add_sim_part(std::uint64_t step, std::uint64_t episodes, std::string state) {
  assembly_.add_sim_part(step, episodes, std::move(state));
  try_checkpoint();
}

// Writes the pending checkpoint once its parts are in, then learns the transitions that waited.
void SyncTraining::try_checkpoint() {
  if (!assembly_.pending()) return;
  const std::size_t episodes = context_.journal.recorder().episodes().size();
  const auto complete = assembly_.complete(episodes);
  if (!complete) {
    context_.events.checkpoint_waits(assembly_.missing(episodes));
    return;
  }
  context_.events.checkpoint_waits("");
  const std::uint64_t step = complete->step;
  try {
    context_.events.info(context_.journal.write_checkpoint(step, context_.run_seconds(), complete->sim_state,
                                                           context_.learner, OpenEpisodes::kRefused,
                                                           context_.crash_hook));
    checkpoint_step_ = step;
  } catch (const std::exception& e) {
    // The run goes on; the previous checkpoint stays the one to resume from.
    context_.events.error("could not write the checkpoint at " + std::to_string(step) + " steps: " + e.what());
  }
  assembly_.written();
  while (!held_.empty() && !assembly_.holds(held_.front().record.total_step)) {
    const Held next = std::move(held_.front());
    held_.pop_front();
    add_transition(next.record, next.gate_version);
  }
}

}  // namespace tla
