#include "tla_core/run/clocked_sim.h"

#include <gtest/gtest.h>

#include <limits>
#include <memory>

#include "tla_core/common/error.h"
#include "tla_core/envs/pendulum.h"

namespace tla {
namespace {

std::unique_ptr<SimDriver> make_driver() {
  SimConfig c;
  c.seed = 5;
  c.total_steps = 400;
  c.start_steps = 100;
  c.eval_frequency = 0;
  c.eval_episodes = 1;
  return std::make_unique<SimDriver>(std::make_unique<Pendulum>(), std::make_unique<Pendulum>(), c);
}

ExecutedAction action_for(const Observation& o, float value) {
  ExecutedAction a;
  a.episode = o.episode;
  a.step = o.step;
  a.action = Vector::Constant(1, value);
  a.decision = true;
  return a;
}

const Observation& first_observation(const std::vector<SimEvent>& events) {
  for (const auto& e : events) {
    if (const auto* o = std::get_if<Observation>(&e)) return *o;
  }
  throw std::runtime_error("no observation");
}

}  // namespace

TEST(ClockedSim, StepsWithTheOfferedActionAtTheTick) {
  const std::unique_ptr<SimDriver> driver = make_driver();
  ClockedSim sim(*driver);
  driver->start();
  const Observation at = driver->current();
  ASSERT_TRUE(sim.offer(action_for(at, 0.5f)));
  const ClockedSim::Tick tick = sim.tick();
  EXPECT_EQ(tick.held_action.size(), 0);
  EXPECT_EQ(sim.deadline_misses(), 0u);
  EXPECT_EQ(first_observation(tick.events).step, at.step + 1);
}

TEST(ClockedSim, AMissedDeadlineHoldsTheEpisodesLastActionZerosAtItsStart) {
  const std::unique_ptr<SimDriver> driver = make_driver();
  ClockedSim sim(*driver);
  // A plain driver given the same actions explicitly: the held steps are steps with those.
  std::unique_ptr<SimDriver> twin = make_driver();
  driver->start();
  twin->start();
  ClockedSim::Tick tick = sim.tick();  // nothing offered at the episode's first step
  ASSERT_EQ(tick.held_action.size(), 1);
  EXPECT_EQ(tick.held_action[0], 0.0f);
  ExecutedAction zeros = action_for(twin->current(), 0.0f);
  zeros.decision = false;
  twin->on_action(zeros);
  ASSERT_TRUE(sim.offer(action_for(driver->current(), 0.7f)));
  sim.tick();
  twin->on_action(action_for(twin->current(), 0.7f));
  tick = sim.tick();  // missed: holds 0.7
  ASSERT_EQ(tick.held_action.size(), 1);
  EXPECT_FLOAT_EQ(tick.held_action[0], 0.7f);
  ExecutedAction held = action_for(twin->current(), 0.7f);
  held.decision = false;
  twin->on_action(held);
  EXPECT_EQ(sim.deadline_misses(), 2u);
  EXPECT_EQ(driver->current().state, twin->current().state);
  EXPECT_EQ(driver->current().step, 3);
}

TEST(ClockedSim, TheEpisodeSummaryCountsItsMissedDeadlines) {
  const std::unique_ptr<SimDriver> driver = make_driver();
  ClockedSim sim(*driver);
  driver->start();
  int offered = 0;
  std::optional<EpisodeSummary> first;
  while (!first) {
    const Observation& at = driver->current();
    // Every third step misses.
    if (at.step % 3 != 0) {
      ASSERT_TRUE(sim.offer(action_for(at, 0.1f)));
      ++offered;
    }
    for (const auto& e : sim.tick().events) {
      if (const auto* s = std::get_if<EpisodeSummary>(&e)) first = *s;
    }
  }
  EXPECT_EQ(first->length, 200);
  EXPECT_EQ(first->deadline_misses, 200 - offered);
  EXPECT_EQ(first->deadline_misses, 67);
  // A held step is no decision.
  EXPECT_EQ(first->decisions, offered);
}

TEST(ClockedSim, AnActionOfAnotherStepIsLateAndKeepsNothing) {
  const std::unique_ptr<SimDriver> driver = make_driver();
  ClockedSim sim(*driver);
  driver->start();
  const Observation at = driver->current();
  ExecutedAction stale = action_for(at, 0.3f);
  stale.step = at.step + 1;
  EXPECT_FALSE(sim.offer(stale));
  EXPECT_EQ(sim.late_actions(), 1u);
  const ClockedSim::Tick tick = sim.tick();
  EXPECT_EQ(tick.held_action.size(), 1);  // the stale one was not applied
  // The action offered for the step just taken comes after its deadline.
  EXPECT_FALSE(sim.offer(action_for(at, 0.3f)));
  EXPECT_EQ(sim.late_actions(), 2u);
}

TEST(ClockedSim, AMalformedActionIsRejectedWhateverItsStep) {
  const std::unique_ptr<SimDriver> driver = make_driver();
  ClockedSim sim(*driver);
  driver->start();
  ExecutedAction wrong_size = action_for(driver->current(), 0.1f);
  wrong_size.action = Vector::Zero(3);
  EXPECT_THROW(sim.offer(wrong_size), InvalidInput);
  ExecutedAction not_finite = action_for(driver->current(), std::numeric_limits<float>::quiet_NaN());
  not_finite.step += 5;
  EXPECT_THROW(sim.offer(not_finite), InvalidInput);
  EXPECT_EQ(sim.late_actions(), 0u);
  EXPECT_EQ(driver->current().step, 0);
}

TEST(ClockedSim, RunsToTheEndAndThenTicksDoNothing) {
  const std::unique_ptr<SimDriver> driver = make_driver();
  ClockedSim sim(*driver);
  driver->start();
  while (!driver->finished()) sim.tick();
  EXPECT_EQ(driver->total_steps(), 400u);
  EXPECT_TRUE(sim.tick().events.empty());
  EXPECT_GT(sim.deadline_misses(), 400u);  // the evaluations' steps too
}

}  // namespace tla
