#include "tla_core/run/async_training.h"

#include <utility>

#include "tla_core/common/error.h"
#include "tla_core/run/run_journal.h"
#include "tla_core/run/train_config.h"

namespace tla {

AsyncTraining::AsyncTraining(TrainingContext context)
    : context_(std::move(context)), budget_(context_.config.updates_per_step, context_.config.start_steps) {
  start_thread();
}

void AsyncTraining::start_thread() { thread_ = std::make_unique<AsyncLearner>(context_.learner, budget_); }

std::optional<RunStateHeader> AsyncTraining::resume() {
  if (resumed_ || pushed_ > 0 || !thread_) throw InvalidInput("resume: expected once, before the first transition");
  // Nothing pushed, the thread has nothing to do: it stops while the learner is restored, and a
  // new one goes on from there, unless the training had ended (it would update the final weights).
  thread_->finish();
  thread_.reset();
  std::optional<RunStateHeader> header;
  try {
    header = context_.journal.resume(context_.learner, context_.events.warn);
  } catch (...) {
    start_thread();  // as it was: the caller may go on from the start
    throw;
  }
  if (header) pushed_ = checkpoint_step_ = header->step;
  // With or without a checkpoint, the policies may hold the earlier learner's weights.
  resumed_ = true;
  if (pushed_ >= context_.config.steps) {
    const LearnerStats restored = context_.learner.stats();
    final_stats_ = AsyncStats{};
    final_stats_->transitions = restored.transitions;
    final_stats_->updates = restored.updates;
    final_stats_->update_to_data = budget_.ratio(restored.updates, restored.transitions);
    keep_final_weights(0);
  } else {
    start_thread();
  }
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
    write_checkpoint(pushed_);
  }
  return Input::kUsed;
}

// With no sim part (the sims never go back); on the thread once it has stored every step pushed.
void AsyncTraining::write_checkpoint(std::uint64_t step) {
  try {
    std::string line;
    const auto write = [&](Learner& learner) {
      line = context_.journal.write_checkpoint(step, context_.run_seconds(), "", learner, OpenEpisodes::kDropped,
                                               context_.crash_hook);
    };
    if (thread_) {
      thread_->run_parked(write);
    } else {
      write(context_.learner);
    }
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
  keep_final_weights(offset);
  end_checkpoint_due_ = context_.config.checkpoint_period() > 0;
}

void AsyncTraining::write_end_checkpoint() {
  if (!end_checkpoint_due_) return;
  end_checkpoint_due_ = false;
  // At the run's step count even if transitions were lost: a learner that goes on from it knows
  // the training has ended.
  write_checkpoint(context_.config.steps);
}

void AsyncTraining::keep_final_weights(std::uint64_t version_offset) {
  const Learner& learner = context_.learner;
  final_weights_ = std::make_shared<LearnerSnapshot>(
      LearnerSnapshot{learner.slow_actor(), learner.fast_actor(), learner.gate_network(),
                      learner.version() + version_offset, learner.stats(), learner.stored()});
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
