// A thread kept alive to run its owner's tasks one at a time. The training step hands half of
// its updates to one every step: starting and joining a thread per step costs a measurable part
// of the step (docs/benchmarks.md, design decisions; learner_benchmark measures it).
#pragma once

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace tla {

class WorkerThread {
 public:
  WorkerThread();
  // Waits for the task in progress, then stops the thread.
  ~WorkerThread();
  WorkerThread(const WorkerThread&) = delete;
  WorkerThread& operator=(const WorkerThread&) = delete;

  // Runs task on the worker and returns at once. Throws std::logic_error if a task is still
  // running (wait for it first).
  void start(std::function<void()> task);
  // Blocks until the task started last has returned; rethrows what it threw. Returns at once
  // if no task was started.
  void wait();
  // Runs theirs on the worker and ours on this thread, and returns once both have. It waits for
  // theirs even when ours throws (their captures may refer to this frame), then rethrows ours,
  // else what theirs threw.
  void run_beside(std::function<void()> theirs, const std::function<void()>& ours);

 private:
  void run();

  std::mutex mutex_;
  std::condition_variable changed_;
  std::function<void()> task_;
  bool busy_ = false;
  bool stopping_ = false;
  std::exception_ptr error_;
  std::thread thread_;  // last: starts once the members it reads exist
};

}  // namespace tla
