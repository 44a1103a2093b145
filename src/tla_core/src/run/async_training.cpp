#include "tla_core/run/async_training.h"

#include <utility>

#include "tla_core/common/error.h"
#include "tla_core/run/run_journal.h"
#include "tla_core/run/train_config.h"

namespace tla {

AsyncTraining::AsyncTraining(TrainingContext context)
    : context_(std::move(context)),
      thread_(std::make_unique<AsyncLearner>(
          context_.learner, UpdateBudget(context_.config.updates_per_step, context_.config.start_steps))) {}

std::optional<RunStateHeader> AsyncTraining::resume() {
  if (resumed_ || pushed_ > 0 || !thread_) throw InvalidInput("resume: expected once, before the first transition");
  std::optional<RunStateHeader> header;
  // The learner is the thread's: it restores it between two updates.
  thread_->run_parked([&](Learner& learner) { header = context_.journal.resume(learner, context_.events.warn); });
  if (header) pushed_ = checkpoint_step_ = header->step;
  // With or without a checkpoint, the policies may hold the earlier learner's weights.
  resumed_ = true;
  return header;
}

Input AsyncTraining::push(const StepRecord& record, std::uint64_t behaviour_version) {
  if (!thread_) return Input::kDuplicate;  // after the training ended
  try {
    context_.learner.check_values(record);
  } catch (const std::exception& e) {
    context_.events.error("rejected transition (actor group " + std::to_string(record.actor) + " episode " +
                          std::to_string(record.episode) + " step " + std::to_string(record.step) + "): " + e.what());
    return Input::kRejected;
  }
  // The policies act with the weights of the learner before this one: go on from their version,
  // from the first transition on (also one of an episode whose rest is dropped below).
  if (resumed_ && behaviour_version > thread_->latest()->version) thread_->continue_versions_after(behaviour_version);
  if (record.actor >= sequences_.size()) sequences_.resize(record.actor + 1);
  RecordSequence& sequence = sequences_[record.actor];
  try {
    sequence.check(record);
  } catch (const InvalidInput&) {
    // A record lost on the way breaks the group's episode: the rest of it is dropped (the learner
    // would reject it), and the group goes on at its next episode's start.
    ++dropped_;
    return Input::kDropped;
  }
  sequence.accept(record);
  thread_->push(record, behaviour_version);
  const std::uint64_t period = context_.config.checkpoint_period();
  if (++pushed_ >= context_.config.steps) {
    end();
  } else if (period > 0 && pushed_ % period == 0) {
    write_checkpoint();
  }
  return Input::kUsed;
}

// The checkpoint at the pushed step count: the learner, once its thread has stored every step
// pushed, and the run's files, with no sim part (the sims never go back).
void AsyncTraining::write_checkpoint() {
  const std::uint64_t step = pushed_;
  try {
    std::string line;
    thread_->run_parked([&](Learner& learner) {
      line = context_.journal.write_checkpoint(step, context_.run_seconds(), "", learner, OpenEpisodes::kDropped,
                                               context_.crash_hook);
    });
    checkpoint_step_ = step;
    context_.events.info(line);
  } catch (const std::exception& e) {
    // The run goes on; the previous checkpoint stays the one to resume from.
    context_.events.error("could not write the checkpoint at " + std::to_string(step) + " steps: " + e.what());
  }
}

void AsyncTraining::end() {
  if (!thread_) return;
  const std::uint64_t offset = thread_->version_offset();
  final_stats_ = thread_->finish();
  final_stats_->dropped += dropped_;
  thread_.reset();
  const Learner& learner = context_.learner;
  final_weights_ = std::make_shared<LearnerSnapshot>(LearnerSnapshot{learner.slow_actor(), learner.fast_actor(),
                                                                     learner.gate_network(), learner.version() + offset,
                                                                     learner.stats(), learner.stored()});
}

std::shared_ptr<const LearnerSnapshot> AsyncTraining::weights_to_send() {
  const std::shared_ptr<const LearnerSnapshot> latest = thread_ ? thread_->latest() : final_weights_;
  if (!latest || latest == sent_) return nullptr;
  sent_ = latest;
  return sent_;
}

std::shared_ptr<const LearnerSnapshot> AsyncTraining::acting_weights() const {
  if (final_weights_) return final_weights_;
  return sent_ ? sent_ : thread_->latest();
}

AsyncStats AsyncTraining::stats() const {
  if (final_stats_) return *final_stats_;
  AsyncStats stats = thread_->progress();
  stats.dropped = dropped_;
  return stats;
}

std::uint64_t AsyncTraining::version() const { return thread_ ? thread_->latest()->version : final_weights_->version; }

LearnerStats AsyncTraining::learner_stats() const {
  if (!thread_) return context_.learner.stats();
  LearnerStats stats = thread_->latest()->stats;
  const AsyncStats progress = thread_->progress();
  stats.transitions = progress.transitions;
  stats.updates = progress.updates;
  return stats;
}

StoredTransitions AsyncTraining::stored() const {
  return thread_ ? thread_->latest()->stored : context_.learner.stored();
}

}  // namespace tla
