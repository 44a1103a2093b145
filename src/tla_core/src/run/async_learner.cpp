#include "tla_core/run/async_learner.h"

#include <utility>

namespace tla {

AsyncLearner::AsyncLearner(Learner& learner, UpdateBudget budget) : learner_(learner), budget_(budget) {
  publish();
  thread_ = std::thread([this] { loop(); });
}

AsyncLearner::~AsyncLearner() { stop(); }

void AsyncLearner::push(const StepRecord& record, std::uint64_t behaviour_version) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    pushed_.push_back(Pushed{record, behaviour_version});
    ++pushed_count_;
  }
  wake_.notify_one();
}

std::shared_ptr<const LearnerSnapshot> AsyncLearner::latest() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

void AsyncLearner::publish() {
  auto networks = std::make_shared<LearnerSnapshot>(
      LearnerSnapshot{learner_.slow_actor(), learner_.fast_actor(), learner_.gate_network(), learner_.version(),
                      learner_.stats(), learner_.stored()});
  const std::lock_guard<std::mutex> lock(mutex_);
  latest_ = std::move(networks);
}

AsyncStats AsyncLearner::progress() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return progress_;
}

// The thread's counts, copied where progress() reads them.
void AsyncLearner::update_progress() {
  AsyncStats copy = stats_;
  copy.transitions = learner_.stats().transitions;
  copy.updates = learner_.stats().updates;
  copy.update_to_data = budget_.ratio(copy.updates, copy.transitions);
  const std::lock_guard<std::mutex> lock(mutex_);
  progress_ = std::move(copy);
}

void AsyncLearner::loop() {
  try {
    std::vector<Pushed> batch;
    for (;;) {
      bool stopping = false;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        // Sleep only when there is nothing to store and the budget allows no update.
        wake_.wait(lock, [&] {
          return stopping_ || !pushed_.empty() ||
                 budget_.may_update(learner_.stats().updates, learner_.stats().transitions);
        });
        batch.swap(pushed_);
        stopping = stopping_;
      }
      for (const Pushed& p : batch) {
        stats_.lag.add(learner_.version(), p.behaviour_version);
        learner_.store(p.record);
      }
      batch.clear();
      if (stopping) break;
      // One round: as many updates as the budget allows now, then a new copy for the actor.
      bool updated = false;
      while (budget_.may_update(learner_.stats().updates, learner_.stats().transitions)) {
        learner_.update_once();
        updated = true;
        const std::lock_guard<std::mutex> lock(mutex_);
        if (!pushed_.empty() || stopping_) break;  // store the new steps first
      }
      if (updated) publish();
      update_progress();
    }
  } catch (...) {
    failure_ = std::current_exception();
    failed_ = true;
  }
}

void AsyncLearner::stop() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
}

AsyncStats AsyncLearner::finish() {
  stop();
  if (failure_) std::rethrow_exception(failure_);
  stats_.transitions = learner_.stats().transitions;
  stats_.updates = learner_.stats().updates;
  stats_.update_to_data = budget_.ratio(stats_.updates, stats_.transitions);
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stats_.dropped = pushed_count_ - stats_.transitions;
  }
  return stats_;
}

}  // namespace tla
