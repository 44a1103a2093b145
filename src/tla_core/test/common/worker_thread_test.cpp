#include "tla_core/common/worker_thread.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>

namespace tla {
namespace {

TEST(WorkerThread, RunsEachTaskOnItsOwnThreadBeforeWaitReturns) {
  WorkerThread worker;
  std::thread::id first, second;
  int runs = 0;
  worker.start([&] {
    first = std::this_thread::get_id();
    ++runs;
  });
  worker.wait();
  worker.start([&] {
    second = std::this_thread::get_id();
    ++runs;
  });
  worker.wait();
  EXPECT_EQ(runs, 2);
  EXPECT_NE(first, std::this_thread::get_id());
  EXPECT_EQ(first, second);  // the same thread, kept between tasks
}

TEST(WorkerThread, WaitRethrowsTheTasksErrorOnceAndTheWorkerGoesOn) {
  WorkerThread worker;
  worker.start([] { throw std::runtime_error("task failed"); });
  EXPECT_THROW(worker.wait(), std::runtime_error);
  worker.wait();  // the error was reported; nothing is pending
  bool ran = false;
  worker.start([&] { ran = true; });
  worker.wait();
  EXPECT_TRUE(ran);
}

TEST(WorkerThread, StartWhileBusyIsRefused) {
  WorkerThread worker;
  std::atomic<bool> release{false};
  worker.start([&] {
    while (!release) std::this_thread::yield();
  });
  EXPECT_THROW(worker.start([] {}), std::logic_error);
  release = true;
  worker.wait();
}

TEST(WorkerThread, DestructorWaitsForTheTaskInProgress) {
  std::atomic<bool> finished{false};
  {
    WorkerThread worker;
    worker.start([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      finished = true;
    });
  }
  EXPECT_TRUE(finished);
}

TEST(WorkerThread, WaitWithoutATaskReturns) {
  WorkerThread worker;
  worker.wait();
}

}  // namespace
}  // namespace tla
