// A one-shot signal from one thread to another that a phase of work is done, or that it failed,
// so that the waiting thread gives up instead of waiting for ever.
#pragma once

#include <condition_variable>
#include <mutex>
#include <stdexcept>

namespace tla {

class Handoff {
 public:
  struct Abandoned : std::runtime_error {
    Abandoned() : std::runtime_error("the work this thread waited for failed") {}
  };

  void done() { settle(State::kDone); }
  void failed() { settle(State::kFailed); }
  // Blocks until done() or failed(); throws Abandoned after failed().
  void wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    settled_.wait(lock, [this] { return state_ != State::kPending; });
    if (state_ == State::kFailed) throw Abandoned();
  }

 private:
  enum class State { kPending, kDone, kFailed };
  void settle(State state) {  // the first call decides
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (state_ != State::kPending) return;
      state_ = state;
    }
    settled_.notify_all();
  }

  std::mutex mutex_;
  std::condition_variable settled_;
  State state_ = State::kPending;
};

}  // namespace tla
