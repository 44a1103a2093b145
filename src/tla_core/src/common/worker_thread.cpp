#include "tla_core/common/worker_thread.h"

#include <stdexcept>
#include <utility>

namespace tla {

WorkerThread::WorkerThread() : thread_([this] { run(); }) {}

WorkerThread::~WorkerThread() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return !busy_; });
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void WorkerThread::start(std::function<void()> task) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (busy_) throw std::logic_error("WorkerThread::start: a task is still running");
    task_ = std::move(task);
    error_ = nullptr;
    busy_ = true;
  }
  changed_.notify_all();
}

void WorkerThread::wait() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return !busy_; });
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void WorkerThread::run_beside(std::function<void()> theirs, const std::function<void()>& ours) {
  start(std::move(theirs));
  try {
    ours();
  } catch (...) {
    try {
      wait();
    } catch (...) {  // ours failed first: its error is the one worth reporting
    }
    throw;
  }
  wait();
}

void WorkerThread::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return busy_ || stopping_; });
    if (busy_) {
      std::function<void()> task = std::move(task_);
      lock.unlock();
      std::exception_ptr error;
      try {
        task();
      } catch (...) {
        error = std::current_exception();
      }
      task = nullptr;  // the task's captures go before the owner hears it is done
      lock.lock();
      error_ = error;
      busy_ = false;
      changed_.notify_all();
    } else {
      return;  // stopping, nothing left to run
    }
  }
}

}  // namespace tla
