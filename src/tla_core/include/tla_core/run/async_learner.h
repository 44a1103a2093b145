// The learner of the asynchronous mode, on a thread of its own. The actor pushes each step with
// the version of the weights it acted with and never waits; the thread stores what was pushed,
// runs updates as fast as its core allows while the update budget lets it
// (sync/update_budget.h), and publishes a copy of the policies' networks after each round of
// updates, which the actor takes up at its next step. Not deterministic: how many updates fall
// between two steps depends on the machine. run_parked() hands the learner to a task between two
// updates, with every step pushed before it stored: a checkpoint writes it, a resume restores it.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "tla_core/common/observation.h"
#include "tla_core/metrics/policy_lag.h"
#include "tla_core/nn/mlp.h"
#include "tla_core/sync/update_budget.h"
#include "tla_core/tla/learner.h"

namespace tla {

// The networks the policies act with, and the learner's counts, as they were at `version`.
struct LearnerSnapshot {
  Mlp slow;
  Mlp fast;
  Mlp gate;
  std::uint64_t version = 0;
  LearnerStats stats;
  StoredTransitions stored;
};

struct AsyncStats {
  std::uint64_t transitions = 0;
  std::uint64_t updates = 0;
  double update_to_data = 0.0;  // updates per step stored from start_steps on
  PolicyLag lag;
  std::uint64_t dropped = 0;  // steps pushed but never stored (expected: none)
};

class AsyncLearner {
 public:
  // Starts the thread; `learner` is the thread's until finish().
  AsyncLearner(Learner& learner, UpdateBudget budget);
  AsyncLearner(const AsyncLearner&) = delete;
  AsyncLearner& operator=(const AsyncLearner&) = delete;
  ~AsyncLearner();

  void push(const StepRecord& record, std::uint64_t behaviour_version);
  // The newest networks published (the learner's at the start, before any update).
  std::shared_ptr<const LearnerSnapshot> latest() const;
  // The counts, ratio and lag as of the thread's last round (dropped: 0 until finish()).
  AsyncStats progress() const;
  // Whether the thread stopped on an error (finish() rethrows it): the actor should stop pushing.
  bool failed() const { return failed_.load(); }
  // Stores everything pushed, stops and joins the thread. Rethrows what the thread threw.
  AsyncStats finish();
  // Runs `task` on the thread once it has stored every step pushed before the call, between two
  // updates, and waits for it; then publishes the networks (the task may have replaced them).
  // Rethrows what the task threw, or what the thread stopped on; throws InvalidInput if it was
  // stopped (finish()).
  void run_parked(const std::function<void(Learner&)>& task);
  // The policies hold weights of version `held` from the run's earlier learner (one that died and
  // whose checkpoint this one went on from): the networks go out as the versions after it from now
  // on, so that the policies take them and the lag counts from them.
  void continue_versions_after(std::uint64_t held);
  // What the published versions add to the learner's own (0 until continue_versions_after).
  std::uint64_t version_offset() const;

 private:
  struct Pushed {
    StepRecord record;
    std::uint64_t behaviour_version;
  };
  void loop();
  void run_task(const std::function<void(Learner&)>& task);
  void publish();
  void update_progress();
  void stop();

  Learner& learner_;
  UpdateBudget budget_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<Pushed> pushed_;  // guarded by mutex_
  bool stopping_ = false;       // guarded by mutex_
  bool exited_ = false;         // guarded by mutex_: the loop has returned
  // run_parked's task while it waits, and what it threw; guarded by mutex_.
  const std::function<void(Learner&)>* task_ = nullptr;
  std::exception_ptr task_failure_;
  std::condition_variable task_done_;
  std::uint64_t pushed_count_ = 0;  // guarded by mutex_
  std::uint64_t version_offset_ = 0;  // guarded by mutex_: published version - learner_.version()
  std::shared_ptr<const LearnerSnapshot> latest_;  // guarded by mutex_
  AsyncStats progress_;                            // guarded by mutex_
  AsyncStats stats_;            // the thread's until it is joined
  std::uint64_t stored_ = 0;    // the thread's until it is joined: steps it stored
  std::exception_ptr failure_;  // the thread's until it is joined
  std::atomic<bool> failed_{false};
  std::thread thread_;
};

}  // namespace tla
