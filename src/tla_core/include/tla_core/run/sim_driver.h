// Drives the environments of a run: the training env and its episodes, evaluations of
// eval_episodes deterministic episodes on a separate env seeded seed + 100 (at the start, every
// eval_frequency training steps, and at the end), the observation stream the policies act on,
// and the per-episode metrics. The sim node and the in-process trainer both run it.
#pragma once

#include <cstdint>
#include <memory>
#include <variant>
#include <vector>

#include "tla_core/envs/decision_budget.h"
#include "tla_core/envs/env.h"
#include "tla_core/metrics/episode_metrics.h"

namespace tla {

class ArchiveReader;
class ArchiveWriter;

struct SimConfig {
  std::uint64_t seed = 0;
  std::uint64_t total_steps = 0;
  std::uint64_t start_steps = 0;
  std::uint64_t eval_frequency = 0;  // 0: evaluate only at the start and at the end
  int eval_episodes = 10;
  bool sync = true;  // stamp observations with the weights version the policies must use
  int decision_budget = -1;     // Decision-Bounded MDP: decisions per episode, -1 unbounded
  double budget_penalty = 0.0;  // added to the reward of the step that spends the budget
  // Several actor groups of one run (the asynchronous mode): group g counts the run's training
  // steps g, g + groups, g + 2 groups, ... and its episodes the same way, so the counts of all
  // groups together are the run's; only group 0 evaluates.
  std::uint32_t actor_group = 0;
  std::uint32_t actor_groups = 1;
};

using SimEvent = std::variant<Observation, EpisodeSummary>;

class SimDriver {
 public:
  SimDriver(std::unique_ptr<Env> train_env, std::unique_ptr<Env> eval_env, const SimConfig& config);

  // Resets and returns the first events (the first observation to act on is the last one).
  std::vector<SimEvent> start();
  // At a checkpoint: the driver waits at the first observation of a training episode (so no env
  // is mid-episode). Saves what resuming needs: the training env's random stream as it was
  // before this episode's reset, the episode and step counters. Throws InvalidInput elsewhere.
  void save(ArchiveWriter& out) const;
  // On a driver just built from the same config, in place of start(): goes back to the saved
  // point (the training env reset again from the saved stream, to the same start) and returns
  // its observation to act on.
  std::vector<SimEvent> resume(ArchiveReader& in);
  // Validates the action against the observation being acted on (episode, step, size, finite)
  // and steps. Throws InvalidInput and changes nothing if it is rejected.
  std::vector<SimEvent> on_action(const ExecutedAction& action);

  bool finished() const { return finished_; }
  bool evaluating() const { return evaluating_; }
  const Observation& current() const { return current_; }
  std::uint64_t total_steps() const { return total_steps_; }
  // Episode summaries returned so far (a resumed driver counts those before its checkpoint).
  std::uint64_t episodes_ended() const { return episodes_ended_; }
  const Env& train_env() const { return *train_env_; }
  // The env the current observation comes from: the evaluation env during an evaluation.
  const Env& acting_env() const { return evaluating_ ? *eval_env_ : *train_env_; }

 private:
  Observation make_observation(const Vector& state, int step, ActMode mode, std::uint64_t episode) const;
  void begin_evaluation(std::vector<SimEvent>& out);
  void begin_eval_episode(std::vector<SimEvent>& out);
  void begin_train_episode();
  void publish_current(std::vector<SimEvent>& out);
  ActMode train_mode() const;
  bool evaluates() const { return config_.actor_group == 0; }

  std::unique_ptr<Env> train_env_;
  std::unique_ptr<Env> eval_env_;
  SimConfig config_;
  std::uint64_t next_episode_ = 0;
  std::uint64_t total_steps_ = 0;
  std::uint64_t episodes_ended_ = 0;
  bool started_ = false;
  bool finished_ = false;
  bool evaluating_ = false;
  int eval_done_ = 0;
  Observation current_;         // the observation being acted on
  Observation train_current_;   // the training observation paused during an evaluation
  EpisodeMetrics train_metrics_;
  EpisodeMetrics eval_metrics_;
  std::string train_reset_state_;  // the training env's random stream before its last reset
  bool train_reset_seeded_ = false;  // that reset reseeded the stream (the run's first)
  DecisionBudget train_budget_;
  DecisionBudget eval_budget_;
};

}  // namespace tla
