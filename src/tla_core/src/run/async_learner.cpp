#include "tla_core/run/async_learner.h"

#include <utility>

#include "tla_core/common/error.h"

namespace tla {

AsyncLearner::AsyncLearner(Learner& learner, UpdateBudget budget) : learner_(learner), budget_(budget) {
  publish();
  update_progress();  // a learner restored from a checkpoint has counts already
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
  networks->version += version_offset_;
  latest_ = std::move(networks);
}

std::uint64_t AsyncLearner::version_offset() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return version_offset_;
}

void AsyncLearner::continue_versions_after(std::uint64_t held) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (held < latest_->version) return;
  const std::uint64_t step = held + 1 - latest_->version;
  version_offset_ += step;
  auto renumbered = std::make_shared<LearnerSnapshot>(*latest_);
  renumbered->version += step;
  latest_ = std::move(renumbered);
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
      const std::function<void(Learner&)>* task = nullptr;
      std::uint64_t offset = 0;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        // Sleep only when there is nothing to store or run and the budget allows no update.
        wake_.wait(lock, [&] {
          return stopping_ || task_ || !pushed_.empty() ||
                 budget_.may_update(learner_.stats().updates, learner_.stats().transitions);
        });
        // Taken together: the steps pushed before a task are in this batch or were stored before.
        batch.swap(pushed_);
        stopping = stopping_;
        task = task_;
        offset = version_offset_;
      }
      for (const Pushed& p : batch) {
        stats_.lag.add(learner_.version() + offset, p.behaviour_version);
        learner_.store(p.record);
        ++stored_;
      }
      batch.clear();
      if (task) run_task(*task);
      if (stopping) break;
      // One round: as many updates as the budget allows now, then a new copy for the actor.
      bool updated = false;
      while (budget_.may_update(learner_.stats().updates, learner_.stats().transitions)) {
        learner_.update_once();
        updated = true;
        const std::lock_guard<std::mutex> lock(mutex_);
        if (!pushed_.empty() || stopping_ || task_) break;  // store the new steps, or run the task, first
      }
      if (updated) publish();
      update_progress();
    }
  } catch (...) {
    failure_ = std::current_exception();
    failed_ = true;
  }
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    exited_ = true;
  }
  task_done_.notify_all();
}

void AsyncLearner::run_task(const std::function<void(Learner&)>& task) {
  std::exception_ptr failure;
  try {
    task(learner_);
  } catch (...) {
    failure = std::current_exception();
  }
  publish();
  update_progress();
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    task_ = nullptr;
    task_failure_ = failure;
  }
  task_done_.notify_all();
}

void AsyncLearner::run_parked(const std::function<void(Learner&)>& task) {
  std::exception_ptr failure;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    task_ = &task;
    wake_.notify_one();
    task_done_.wait(lock, [&] { return task_ == nullptr || exited_; });
    if (task_) {  // the thread had stopped, or stopped before it took the task: on its error, that
      task_ = nullptr;
      if (failure_) std::rethrow_exception(failure_);  // written before exited_, which the lock guards
      throw InvalidInput("learner: its thread has stopped; expected it running");
    }
    failure = task_failure_;
    task_failure_ = nullptr;
  }
  if (failure) std::rethrow_exception(failure);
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
    // Not the learner's count: a learner restored from a checkpoint holds transitions of before.
    stats_.dropped = pushed_count_ - stored_;
  }
  return stats_;
}

}  // namespace tla
