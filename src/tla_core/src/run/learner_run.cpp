#include "tla_core/run/learner_run.h"

#include <cstdio>
#include <limits>

#include "tla_core/common/error.h"
#include "tla_core/metrics/evaluation.h"
#include "tla_core/run/components.h"

namespace tla {

namespace {

// Where the journal writes: the run directory when learning; nothing when evaluating saved
// weights, which records nothing of the training run's files.
std::string journal_dir(const LearnerRun::Options& options) {
  if (options.run_dir.empty()) throw InvalidInput("run_dir: expected a directory for the run's results");
  return options.weights_dir.empty() ? options.run_dir : std::string();
}

}  // namespace

LearnerRun::LearnerRun(const TrainConfig& config, Options options, Events events, std::function<double()> seconds)
    : config_(config),
      options_(std::move(options)),
      events_(std::move(events)),
      seconds_(std::move(seconds)),
      started_(seconds_()),
      learner_(make_learner(config_)),
      journal_(config_, journal_dir(options_)),
      assembly_(config_.checkpoint_period(), config_.steps),
      demand_(config_.algo, config_.slow_period) {
  complete_ = learning() && options_.complete;
  if (!learning()) load_weights(*learner_, options_.weights_dir);
  progress_.emplace(learner_->stats().transitions, config_.steps, learner_->stats());
  if (asynchronous() && !complete_) {
    async_ = std::make_unique<AsyncLearner>(*learner_, UpdateBudget(config_.updates_per_step, config_.start_steps));
  }
}

LearnerRun::SimResume LearnerRun::resume() {
  std::optional<RunStateHeader> header;
  if (asynchronous()) {
    if (pushed_ > 0 || !async_) throw InvalidInput("resume: expected before the first transition");
    // The learner is the thread's: it restores it between two updates.
    async_->run_parked([&](Learner& learner) { header = journal_.resume(learner, events_.warn); });
    if (header) pushed_ = header->step;
    // With or without a checkpoint, the policies may hold the earlier learner's weights.
    resumed_ = true;
  } else {
    header = journal_.resume(*learner_, events_.warn);
  }
  SimResume point;
  const RunRecorder& recorder = journal_.recorder();
  if (header) {
    assembly_.resumed_at(header->step);
    wall_before_ = header->wall_seconds;
    point.step = header->step;
    point.episodes = recorder.episodes().size();
    point.state = header->sim_state;
    const std::string who = asynchronous() ? std::string("the learner") : "generation " + std::to_string(options_.generation);
    events_.info(who + " goes on from " + journal_.checkpoint_state_path(header->step) + " (" +
                 std::to_string(header->step) + " training steps, " + std::to_string(recorder.evaluations().size()) +
                 " evaluations)" + (asynchronous() ? "; the sims go on where they are" : ""));
  } else {
    events_.info("generation " + std::to_string(options_.generation) + ": no checkpoint in " +
                 journal_.checkpoint_directory() + ", the run starts from the beginning");
  }
  for (const auto& episode : recorder.episodes()) recorded_episodes_.insert(episode.episode);
  // This process's rate: the learner now holds the transitions before the checkpoint.
  progress_.emplace(stats().transitions, config_.steps, stats());
  return point;
}

Input LearnerRun::add_transition(const StepRecord& record, std::uint64_t gate_version) {
  if (asynchronous()) return push(record, gate_version);
  // Training step t's transition is the t-th: one below the count learned is a repeat.
  if (record.total_step < learner_->stats().transitions) return Input::kDuplicate;
  if (assembly_.holds(record.total_step)) {
    held_.push_back(Held{record, gate_version});
    return Input::kUsed;
  }
  try {
    learn(record, gate_version);
  } catch (const std::exception& e) {
    learner_->count_rejected();
    events_.error("rejected transition (episode " + std::to_string(record.episode) + " step " +
                  std::to_string(record.step) + " total_step " + std::to_string(record.total_step) + "): " + e.what());
    return Input::kRejected;
  }
  return Input::kUsed;
}

void LearnerRun::learn(const StepRecord& record, std::uint64_t gate_version) {
  const std::uint64_t before = learner_->version();
  learner_->observe(record);
  last_gate_version_ = gate_version;
  demand_.learned(record.episode, record.step, record.gate);
  // The observations that arrived before the update they wait for.
  if (learner_->version() != before) {
    const NetworkUse wanted = demand_.after_update(learner_->version());
    if (wanted.any()) events_.send_weights(wanted);
  }
  // Also during the warm-up, which updates nothing: the checkpoint's other parts may be in.
  assembly_.learned(record);
  try_checkpoint();
}

Input LearnerRun::push(const StepRecord& record, std::uint64_t behaviour_version) {
  if (!async_) return Input::kDuplicate;  // after the training ended
  try {
    learner_->check_values(record);
  } catch (const std::exception& e) {
    events_.error("rejected transition (actor group " + std::to_string(record.actor) + " episode " +
                  std::to_string(record.episode) + " step " + std::to_string(record.step) + "): " + e.what());
    return Input::kRejected;
  }
  // The policies act with the weights of the learner before this one: go on from their version,
  // from the first transition on (also one of an episode whose rest is dropped below).
  if (resumed_ && behaviour_version > async_->latest()->version) async_->continue_versions_after(behaviour_version);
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
  async_->push(record, behaviour_version);
  if (++pushed_ >= config_.steps) {
    end_training();
  } else if (config_.checkpoint_period() > 0 && pushed_ % config_.checkpoint_period() == 0) {
    write_async_checkpoint();
  }
  return Input::kUsed;
}

// The asynchronous mode's checkpoint at the pushed step count: the learner, once its thread has
// stored every step pushed, and the run's files, with no sim part (the sims never go back).
void LearnerRun::write_async_checkpoint() {
  const std::uint64_t step = pushed_;
  try {
    std::string line;
    async_->run_parked([&](Learner& learner) {
      line = journal_.write_checkpoint(step, run_seconds(), "", learner, OpenEpisodes::kDropped, options_.crash_hook);
    });
    checkpoint_step_ = step;
    events_.info(line);
  } catch (const std::exception& e) {
    // The run goes on; the previous checkpoint stays the one to resume from.
    events_.error("could not write the checkpoint at " + std::to_string(step) + " steps: " + e.what());
  }
}

// Stops the learner's thread; its last weights go out next and are the ones the run saves.
void LearnerRun::end_training() {
  if (!async_) return;
  const std::uint64_t offset = async_->version_offset();
  async_final_ = async_->finish();
  async_final_->dropped += dropped_;
  async_.reset();
  final_weights_ = std::make_shared<LearnerSnapshot>(LearnerSnapshot{learner_->slow_actor(), learner_->fast_actor(),
                                                                     learner_->gate_network(), learner_->version() + offset,
                                                                     learner_->stats(), learner_->stored()});
}

std::shared_ptr<const LearnerSnapshot> LearnerRun::weights_to_send() {
  if (!asynchronous()) return nullptr;
  const std::shared_ptr<const LearnerSnapshot> latest = async_ ? async_->latest() : final_weights_;
  if (!latest || (sent_ && latest == sent_)) return nullptr;
  sent_ = latest;
  return sent_;
}

// The weights the policies act with: after the training, its last; before, the newest sent.
std::shared_ptr<const LearnerSnapshot> LearnerRun::acting_weights() const {
  if (final_weights_) return final_weights_;
  return sent_ ? sent_ : async_->latest();
}

std::optional<AsyncStats> LearnerRun::async_stats() const {
  if (async_final_) return async_final_;
  if (!async_) return std::nullopt;
  AsyncStats stats = async_->progress();
  stats.dropped = dropped_;
  return stats;
}

std::uint64_t LearnerRun::version() const {
  if (async_) return async_->latest()->version;
  return learner_->version();
}

LearnerStats LearnerRun::stats() const {
  if (!async_) return learner_->stats();
  LearnerStats stats = async_->latest()->stats;
  const AsyncStats progress = async_->progress();
  stats.transitions = progress.transitions;
  stats.updates = progress.updates;
  return stats;
}

StoredTransitions LearnerRun::stored() const { return async_ ? async_->latest()->stored : learner_->stored(); }

void LearnerRun::add_sim_part(std::uint64_t step, std::uint64_t episodes, std::string state) {
  assembly_.add_sim_part(step, episodes, std::move(state));
  try_checkpoint();
}

// Writes the pending checkpoint once its parts are in, then learns the transitions that waited.
void LearnerRun::try_checkpoint() {
  if (!assembly_.pending()) return;
  const std::size_t episodes = journal_.recorder().episodes().size();
  const auto complete = assembly_.complete(episodes);
  if (!complete) {
    events_.checkpoint_waits(assembly_.missing(episodes));
    return;
  }
  events_.checkpoint_waits("");
  const std::uint64_t step = complete->step;
  try {
    events_.info(journal_.write_checkpoint(step, run_seconds(), complete->sim_state, *learner_, OpenEpisodes::kRefused,
                                                   options_.crash_hook));
    checkpoint_step_ = step;
  } catch (const std::exception& e) {
    // The run goes on; the previous checkpoint stays the one to resume from.
    events_.error("could not write the checkpoint at " + std::to_string(step) + " steps: " + e.what());
  }
  assembly_.written();
  while (!held_.empty() && !assembly_.holds(held_.front().record.total_step)) {
    const Held next = std::move(held_.front());
    held_.pop_front();
    add_transition(next.record, next.gate_version);
  }
}

Input LearnerRun::add_episode(const EpisodeSummary& episode) {
  // Sent again by the sim, or of the run before it went back to a checkpoint.
  if (complete_ || !recorded_episodes_.insert(episode.episode).second) return Input::kDuplicate;
  deadline_misses_ += static_cast<std::uint64_t>(episode.deadline_misses);
  std::optional<std::string> evaluated;
  if (asynchronous()) {
    // The weights the policies act with: the newest sent (the learner's own before any).
    // The final evaluation's episodes: the training has ended, whatever is still on its way.
    if (episode.evaluation && ends_run(episode.total_steps, config_.steps)) end_training();
    const LearnerSnapshot& acting = *acting_weights();
    evaluated = journal_.add_episode(episode, run_seconds(), acting.slow, acting.fast, acting.gate);
  } else {
    evaluated = journal_.add_episode(episode, run_seconds(), *learner_);
    if (learning()) try_checkpoint();
  }
  if (!evaluated) return Input::kUsed;
  events_.info(*evaluated);
  if (!learning()) {
    const std::string table = write_weights_evaluation(options_.run_dir, journal_.recorder().last_evaluation(),
                                                       "evaluation of " + options_.weights_dir);
    events_.info("evaluation (" + std::to_string(journal_.recorder().last_evaluation().episodes) + " episodes):\n" +
                 table);
    complete_ = true;
    events_.completed();
  } else if (journal_.ended()) {
    const std::string table = asynchronous() ? journal_.finish(final_weights_->slow, final_weights_->fast,
                                                               final_weights_->gate)
                                             : journal_.finish(*learner_);
    const double wall = run_seconds();
    char seconds[32];
    std::snprintf(seconds, sizeof(seconds), "%.1f", wall);
    events_.info(std::to_string(stats().transitions) + " training steps in " + seconds + " s (" +
                 format_step_time(stats(), wall) + "); results in " + options_.run_dir);
    if (async_final_) {
      events_.info("async: " + std::to_string(async_final_->updates) + " updates, " +
                   std::to_string(async_final_->update_to_data) + " per step (limit " +
                   std::to_string(config_.updates_per_step) + "); policy lag " + async_final_->lag.summary() + "; " +
                   std::to_string(deadline_misses_) + " deadline misses, " + std::to_string(async_final_->dropped) +
                   " transitions dropped");
    }
    // The last thing the run prints.
    events_.info("final evaluation (" + std::to_string(journal_.recorder().last_evaluation().episodes) +
                 " episodes):\n" + table);
    complete_ = true;
    events_.completed();
  }
  return Input::kUsed;
}

LearnerRun::Wanted LearnerRun::at_observation(const Observation& obs) {
  // The observation an evaluation interrupts comes twice, first not to act on: no repeat.
  const ObservationKey key{obs.episode, obs.step, obs.act};
  Wanted wanted;
  wanted.repeat = last_observation_ == key;
  last_observation_ = key;
  if (asynchronous()) return wanted;  // the newest weights go out as they come (weights_to_send)
  wanted.networks = demand_.at_observation(obs, learner_->version());
  return wanted;
}

ValidThrough LearnerRun::valid_through() const {
  if (learning()) return learner_->valid_through();
  constexpr std::uint64_t kForever = std::numeric_limits<std::uint64_t>::max();
  return {kForever, kForever, kForever};
}

std::optional<std::string> LearnerRun::progress() {
  if (!learning() || complete_) return std::nullopt;
  const RunRecorder& recorder = journal_.recorder();
  const std::optional<double> last_eval =
      recorder.evaluations().empty() ? std::nullopt : std::optional<double>(recorder.last_evaluation().return_mean);
  const LearnerStats now = stats();
  return progress_->update(seconds_() - started_, now.transitions, now, last_eval);
}

}  // namespace tla
