#include "tla_core/common/handoff.h"

#include <gtest/gtest.h>

#include <thread>

namespace tla {

TEST(Handoff, AWaitingThreadWakesWhenTheOtherIsDone) {
  Handoff handoff;
  int value = 0;
  std::thread producer([&] {
    value = 42;
    handoff.done();
  });
  handoff.wait();
  EXPECT_EQ(value, 42);  // the work before done() is visible after wait()
  producer.join();
}

TEST(Handoff, AFailureReachesTheWaiterAsAbandoned) {
  Handoff handoff;
  std::thread producer([&] { handoff.failed(); });
  EXPECT_THROW(handoff.wait(), Handoff::Abandoned);
  producer.join();
}

TEST(Handoff, TheFirstCallDecides) {
  Handoff finished;
  finished.done();
  finished.failed();  // e.g. a later phase of the same thread failing
  EXPECT_NO_THROW(finished.wait());
  Handoff broken;
  broken.failed();
  broken.done();
  EXPECT_THROW(broken.wait(), Handoff::Abandoned);
}

}  // namespace tla
