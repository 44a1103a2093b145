#include "tla_core/sync/handshake.h"

#include <gtest/gtest.h>

namespace tla {
namespace {

Observation obs(int step, std::uint64_t version, ActMode mode = ActMode::kExplore) {
  Observation o;
  o.step = step;
  o.mode = mode;
  o.act = true;
  o.weights_version = version;
  return o;
}

TEST(Handshake, TheVersionOfAStepCountsTheUpdatesBeforeIt) {
  EXPECT_EQ(expected_version(0, 1000), 0u);
  EXPECT_EQ(expected_version(1000, 1000), 0u);
  EXPECT_EQ(expected_version(1003, 1000), 3u);
}

TEST(Handshake, AMessageWithoutValidThroughIsCurrentForItsOwnVersion) {
  EXPECT_EQ(current_through(12, 0), 12u);
  EXPECT_EQ(current_through(12, 15), 15u);
}

TEST(HeldWeights, AreCurrentThroughTheirValidVersionInTheirGenerationOnly) {
  HeldWeights held;
  EXPECT_FALSE(held.ready_for(0, 0));  // nothing received
  held.hold(1, 10, 14);
  EXPECT_TRUE(held.ready_for(1, 10));
  EXPECT_TRUE(held.ready_for(1, 14));
  EXPECT_FALSE(held.ready_for(1, 15));
  EXPECT_FALSE(held.ready_for(0, 12));  // another generation
}

TEST(HeldWeights, ANewerGenerationReplacesAnyVersionAndAStaleMessageNone) {
  HeldWeights held;
  EXPECT_TRUE(held.replaced_by(0, 5));
  held.hold(1, 10, 10);
  EXPECT_TRUE(held.replaced_by(1, 10));   // the same again: the sim re-sent after a stall
  EXPECT_TRUE(held.replaced_by(1, 11));
  EXPECT_FALSE(held.replaced_by(1, 9));   // an older version of this generation
  EXPECT_FALSE(held.replaced_by(0, 50));  // of the run before it went back to a checkpoint
  EXPECT_TRUE(held.replaced_by(2, 3));    // the learner went back: a lower version, newer generation
}

// TLA, tau 3: a window start needs the slow actor and the gate (and the fast actor, which the
// gate may open); inside a window kept slow nothing acts, inside an open one the fast actor.
TEST(WeightsDemand, SendsOnlyWhatAStepMayActWithAndWaitsForItsVersion) {
  WeightsDemand demand(Algorithm::kTla, 3);
  const NetworkUse start = demand.at_observation(obs(0, 5), 5);
  EXPECT_TRUE(start.slow && start.gate && start.fast);
  demand.learned(0, 0, false);  // the gate kept the window slow
  EXPECT_FALSE(demand.at_observation(obs(1, 6), 6).any());
  demand.learned(0, 1, false);
  demand.learned(0, 2, false);
  // The next window asks for version 9 before the learner has made it: nothing now...
  EXPECT_FALSE(demand.at_observation(obs(3, 9), 8).any());
  EXPECT_FALSE(demand.after_update(8).any());
  // ...and all three once it has.
  const NetworkUse later = demand.after_update(9);
  EXPECT_TRUE(later.slow && later.gate && later.fast);
  EXPECT_FALSE(demand.after_update(10).any());  // sent once
  demand.learned(0, 3, true);  // this window's gate opened
  const NetworkUse inside = demand.at_observation(obs(4, 10), 10);
  EXPECT_TRUE(inside.fast && !inside.slow && !inside.gate);
}

TEST(WeightsDemand, NothingActsOnAWarmUpObservation) {
  WeightsDemand demand(Algorithm::kTla, 3);
  EXPECT_FALSE(demand.at_observation(obs(0, 0, ActMode::kWarmup), 0).any());
}

TEST(WeightsDemand, KeepsABoundedNumberOfWants) {
  WeightsDemand demand(Algorithm::kTd3, 1);
  for (std::uint64_t v = 1; v <= WeightsDemand::kMaxWanted + 10; ++v) demand.at_observation(obs(0, v), 0);
  EXPECT_TRUE(demand.after_update(WeightsDemand::kMaxWanted).fast);
  EXPECT_FALSE(demand.after_update(WeightsDemand::kMaxWanted + 10).any());  // the farthest were dropped
}

}  // namespace
}  // namespace tla
