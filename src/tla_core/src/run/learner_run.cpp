#include "tla_core/run/learner_run.h"

#include <cstdio>
#include <limits>

#include "tla_core/common/error.h"
#include "tla_core/metrics/evaluation.h"
#include "tla_core/run/components.h"
#include "tla_core/run/trainer.h"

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
      journal_(config_, journal_dir(options_)) {
  complete_ = learning() && options_.complete;
  if (!learning()) load_weights(*learner_, options_.weights_dir);
  progress_.emplace(learner_->stats().transitions, config_.steps, learner_->stats());
  if (!learning() || complete_) return;
  const TrainingContext context{config_, *learner_, journal_, events_, [this] { return run_seconds(); },
                                options_.crash_hook};
  if (config_.sync) {
    sync_.emplace(context);
  } else {
    async_.emplace(context);
  }
}

LearnerRun::SimResume LearnerRun::resume() {
  // Going back would rewrite the recorded files to the checkpoint's.
  if (!sync_ && !async_) throw InvalidInput("resume: expected a run still learning (this one evaluates saved weights or is complete)");
  std::optional<RunStateHeader> header;
  if (async_) {
    header = async_->resume();
  } else {
    header = journal_.resume(*learner_, events_.warn);
    if (header) sync_->resumed_at(header->step);
  }
  SimResume point;
  const RunRecorder& recorder = journal_.recorder();
  if (header) {
    wall_before_ = header->wall_seconds;
    point.step = header->step;
    point.episodes = recorder.episodes().size();
    point.state = header->sim_state;
    const std::string who = async_ ? std::string("the learner") : "generation " + std::to_string(options_.generation);
    events_.info(who + " goes on from " + journal_.checkpoint_state_path(header->step) + " (" +
                 std::to_string(header->step) + " training steps, " + std::to_string(recorder.evaluations().size()) +
                 " evaluations)" + (async_ ? "; the sims go on where they are" : ""));
  } else {
    events_.info("generation " + std::to_string(options_.generation) + ": no checkpoint in " +
                 journal_.checkpoint_directory() + ", the run starts from the beginning");
  }
  for (const auto& episode : recorder.episodes()) recorded_episodes_.insert(episode.episode);
  // This process's rate: the learner now holds the transitions before the checkpoint.
  progress_.emplace(stats().transitions, config_.steps, stats());
  if (async_ && async_->ended()) evaluate_final_weights();
  return point;
}

// An asynchronous learner started again after the training: the sims have gone on to the final
// evaluation, or past it, and what they sent of it is lost. It runs that evaluation itself, with
// the training's last weights, in process.
void LearnerRun::evaluate_final_weights() {
  events_.info("the training had ended: the learner evaluates its final weights in process (" +
               std::to_string(config_.eval_episodes) + " episodes)");
  const std::shared_ptr<const LearnerSnapshot> last = async_->acting_weights();
  std::uint64_t id = recorded_episodes_.empty() ? 0 : *recorded_episodes_.rbegin() + 1;
  for (EpisodeSummary episode : evaluate_networks(config_, last->slow, last->fast, last->gate)) {
    episode.episode = id++;  // after every episode recorded, as the sims number theirs
    episode.total_steps = config_.steps;
    add_episode(episode);
  }
}

Input LearnerRun::add_transition(const StepRecord& record, std::uint64_t gate_version) {
  if (async_) return async_->push(record, gate_version);
  if (sync_) return sync_->add_transition(record, gate_version);
  return Input::kDuplicate;  // saved weights, or a run complete: nothing more to learn
}

void LearnerRun::add_sim_part(std::uint64_t step, std::uint64_t episodes, std::string state) {
  if (sync_) sync_->add_sim_part(step, episodes, std::move(state));
}

Input LearnerRun::add_episode(const EpisodeSummary& episode) {
  // Sent again by the sim, or of the run before it went back to a checkpoint.
  if (complete_ || !recorded_episodes_.insert(episode.episode).second) return Input::kDuplicate;
  deadline_misses_ += static_cast<std::uint64_t>(episode.deadline_misses);
  std::optional<std::string> evaluated;
  if (async_) {
    // The final evaluation's episodes: the training has ended, whatever is still on its way.
    if (episode.evaluation && ends_run(episode.total_steps, config_.steps)) async_->end();
    async_->write_end_checkpoint();
    const std::shared_ptr<const LearnerSnapshot> acting = async_->acting_weights();
    evaluated = journal_.add_episode(episode, run_seconds(), acting->slow, acting->fast, acting->gate);
  } else {
    evaluated = journal_.add_episode(episode, run_seconds(), *learner_);
    if (sync_) sync_->episode_recorded();
  }
  if (!evaluated) return Input::kUsed;
  events_.info(*evaluated);
  if (!learning()) {
    const std::string table = write_weights_evaluation(
        options_.run_dir, journal_.recorder().last_evaluation(),
        "evaluation of " + options_.weights_dir + held_gate_label(config_),
        options_.run_dir + "/" + weights_evaluation_file(config_));
    events_.info("evaluation (" + std::to_string(journal_.recorder().last_evaluation().episodes) + " episodes):\n" +
                 table);
    complete_ = true;
    events_.completed();
  } else if (journal_.ended()) {
    end_run();
  }
  return Input::kUsed;
}

// The final evaluation is recorded: the run saves its networks and prints what it cost.
void LearnerRun::end_run() {
  std::string table;
  if (async_) {
    const std::shared_ptr<const LearnerSnapshot> last = async_->acting_weights();
    table = journal_.finish(last->slow, last->fast, last->gate);
  } else {
    table = journal_.finish(*learner_);
  }
  const double wall = run_seconds();
  char seconds[32];
  std::snprintf(seconds, sizeof(seconds), "%.1f", wall);
  events_.info(std::to_string(stats().transitions) + " training steps in " + seconds + " s (" +
               format_step_time(stats(), wall) + "); results in " + options_.run_dir);
  if (async_) {
    const AsyncStats last = async_->stats();
    events_.info("async: " + std::to_string(last.updates) + " updates, " + std::to_string(last.update_to_data) +
                 " per step (limit " + std::to_string(config_.updates_per_step) + "); policy lag " +
                 last.lag.summary() + "; " + std::to_string(deadline_misses_) + " deadline misses, " +
                 std::to_string(last.dropped) + " transitions dropped");
  }
  // The last thing the run prints.
  events_.info("final evaluation (" + std::to_string(journal_.recorder().last_evaluation().episodes) +
               " episodes):\n" + table);
  complete_ = true;
  events_.completed();
}

LearnerRun::Wanted LearnerRun::at_observation(const Observation& obs) {
  // The observation an evaluation interrupts comes twice, first not to act on: no repeat.
  const ObservationKey key{obs.episode, obs.step, obs.act};
  Wanted wanted;
  wanted.repeat = last_observation_ == key;
  last_observation_ = key;
  // The asynchronous mode's newest weights go out as they come (weights_to_send).
  if (sync_) wanted.networks = sync_->wanted(obs);
  return wanted;
}

std::shared_ptr<const LearnerSnapshot> LearnerRun::weights_to_send() {
  return async_ ? async_->weights_to_send() : nullptr;
}

void LearnerRun::weights_sent() {
  if (async_) async_->write_end_checkpoint();
}

std::optional<AsyncStats> LearnerRun::async_stats() const {
  if (!async_) return std::nullopt;
  return async_->stats();
}

std::uint64_t LearnerRun::version() const { return async_ ? async_->version() : learner_->version(); }

LearnerStats LearnerRun::stats() const { return async_ ? async_->learner_stats() : learner_->stats(); }

StoredTransitions LearnerRun::stored() const { return async_ ? async_->stored() : learner_->stored(); }

std::uint64_t LearnerRun::checkpoint_step() const {
  if (async_) return async_->checkpoint_step();
  return sync_ ? sync_->checkpoint_step() : 0;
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
