#include "tla_core/common/worker_thread.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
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

TEST(WorkerThread, RunBesideRunsBothTasksOnTwoThreads) {
  WorkerThread worker;
  std::thread::id theirs, ours;
  worker.run_beside([&] { theirs = std::this_thread::get_id(); }, [&] { ours = std::this_thread::get_id(); });
  EXPECT_EQ(ours, std::this_thread::get_id());
  EXPECT_NE(theirs, std::thread::id());
  EXPECT_NE(theirs, ours);
}

TEST(WorkerThread, RunBesideWaitsForTheirsWhenOursThrows) {
  WorkerThread worker;
  std::atomic<bool> theirs_done{false};
  const auto slow = [&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    theirs_done = true;
  };
  try {
    worker.run_beside(slow, [] { throw std::runtime_error("ours"); });
    FAIL() << "expected ours to be rethrown";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "ours");
    EXPECT_TRUE(theirs_done);  // finished before the error left run_beside
  }
  // Theirs' error comes back when ours succeeds, and the worker goes on.
  EXPECT_THROW(worker.run_beside([] { throw std::runtime_error("theirs"); }, [] {}), std::runtime_error);
  int runs = 0;
  worker.run_beside([&] { ++runs; }, [] {});
  EXPECT_EQ(runs, 1);
}

TEST(WorkerThread, WaitWithoutATaskReturns) {
  WorkerThread worker;
  worker.wait();
}

}  // namespace
}  // namespace tla
