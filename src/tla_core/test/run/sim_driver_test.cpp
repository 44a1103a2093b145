#include "tla_core/run/sim_driver.h"

#include <gtest/gtest.h>

#include <limits>
#include <optional>
#include <tuple>

#include "tla_core/common/archive.h"
#include "tla_core/common/error.h"
#include "tla_core/envs/pendulum.h"

namespace tla {
namespace {

SimDriver make_driver(std::uint64_t steps, std::uint64_t eval_frequency, int eval_episodes) {
  SimConfig c;
  c.seed = 3;
  c.total_steps = steps;
  c.start_steps = 100;
  c.eval_frequency = eval_frequency;
  c.eval_episodes = eval_episodes;
  return SimDriver(std::make_unique<Pendulum>(), std::make_unique<Pendulum>(), c);
}

const Observation* last_actable(const std::vector<SimEvent>& events) {
  const Observation* found = nullptr;
  for (const auto& e : events) {
    if (const auto* o = std::get_if<Observation>(&e); o && o->act) found = o;
  }
  return found;
}

ExecutedAction action_for(const Observation& o) {
  ExecutedAction a;
  a.episode = o.episode;
  a.step = o.step;
  a.action = Vector::Constant(1, 0.1f);
  return a;
}

}  // namespace

TEST(SimDriver, EvaluatesAtStartEveryFrequencyAndAtTheEnd) {
  SimDriver sim = make_driver(450, 200, 1);
  std::vector<SimEvent> events = sim.start();
  std::vector<std::uint64_t> eval_steps;
  int train_episodes = 0;
  while (!sim.finished()) {
    const Observation* o = last_actable(events);
    ASSERT_NE(o, nullptr);
    EXPECT_EQ(o->mode == ActMode::kEval, sim.evaluating());
    if (!sim.evaluating()) {
      EXPECT_EQ(o->mode, o->total_steps < 100 ? ActMode::kWarmup : ActMode::kExplore);
    }
    events = sim.on_action(action_for(*o));
    for (const auto& e : events) {
      if (const auto* s = std::get_if<EpisodeSummary>(&e)) {
        if (s->evaluation) {
          eval_steps.push_back(s->total_steps);
        } else {
          ++train_episodes;
        }
      }
    }
  }
  EXPECT_EQ(eval_steps, (std::vector<std::uint64_t>{0, 200, 400, 450}));
  EXPECT_EQ(train_episodes, 2);  // 450 steps of 200-step episodes
  EXPECT_EQ(sim.total_steps(), 450u);
}

TEST(SimDriver, TrainingEpisodeResumesAfterAnEvaluation) {
  SimDriver sim = make_driver(300, 50, 1);
  std::vector<SimEvent> events = sim.start();
  // Skip the first evaluation.
  while (sim.evaluating()) events = sim.on_action(action_for(*last_actable(events)));
  for (int t = 0; t < 50; ++t) events = sim.on_action(action_for(*last_actable(events)));
  // Step 50 ended with an evaluation starting: the post-step observation is not acted on.
  const Observation post = std::get<Observation>(events.front());
  EXPECT_EQ(post.step, 50);
  EXPECT_FALSE(post.act);
  EXPECT_TRUE(sim.evaluating());
  while (sim.evaluating()) events = sim.on_action(action_for(*last_actable(events)));
  const Observation* resumed = last_actable(events);
  EXPECT_EQ(resumed->episode, post.episode);
  EXPECT_EQ(resumed->step, 50);
  EXPECT_EQ(resumed->state, post.state);
}

TEST(SimDriver, RejectsStaleWrongSizeAndNonFiniteActionsWithoutStepping) {
  SimDriver sim = make_driver(100, 0, 1);
  std::vector<SimEvent> events = sim.start();
  const Observation o = *last_actable(events);
  ExecutedAction stale = action_for(o);
  stale.step = o.step + 3;
  EXPECT_THROW(sim.on_action(stale), InvalidInput);
  ExecutedAction wrong = action_for(o);
  wrong.action = Vector::Zero(2);
  EXPECT_THROW(sim.on_action(wrong), InvalidInput);
  ExecutedAction nan = action_for(o);
  nan.action[0] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(sim.on_action(nan), InvalidInput);
  EXPECT_EQ(sim.current().step, o.step);
  events = sim.on_action(action_for(o));  // the right one is still accepted
  EXPECT_EQ(sim.current().step, o.step + 1);
}

TEST(SimDriver, SyncModeStampsTheWeightsVersionThePoliciesNeed) {
  SimDriver sim = make_driver(300, 0, 1);
  std::vector<SimEvent> events = sim.start();
  while (sim.evaluating()) events = sim.on_action(action_for(*last_actable(events)));
  for (int t = 0; t < 150; ++t) events = sim.on_action(action_for(*last_actable(events)));
  const Observation* o = last_actable(events);
  EXPECT_EQ(o->total_steps, 150u);
  EXPECT_EQ(o->weights_version, 50u);  // updates after steps 100..149
}

}  // namespace tla

namespace tla {

// A Decision-Bounded run: every other action is a decision; a budget of 5 ends each episode
// (terminal, penalised once) on the step that spends the fifth, and observations report what is left.
TEST(SimDriver, DecisionBudgetEndsEpisodesAndIsReported) {
  SimConfig c;
  c.seed = 3;
  c.total_steps = 40;
  c.eval_episodes = 1;
  c.decision_budget = 5;
  c.budget_penalty = -50.0;
  SimDriver sim(std::make_unique<Pendulum>(), std::make_unique<Pendulum>(), c);
  std::vector<SimEvent> events = sim.start();
  std::vector<int> lengths;
  int decision_steps = 0;
  while (!sim.finished()) {
    const Observation* o = last_actable(events);
    ASSERT_NE(o, nullptr);
    if (o->step == 0) {
      EXPECT_EQ(o->decisions_left, 5);
      decision_steps = 0;
    }
    ExecutedAction a = action_for(*o);
    a.decision = o->step % 2 == 0;
    decision_steps += a.decision ? 1 : 0;
    events = sim.on_action(a);
    for (const auto& e : events) {
      if (const auto* obs = std::get_if<Observation>(&e); obs && obs->episode == a.episode && obs->step == a.step + 1) {
        EXPECT_EQ(obs->decisions_left, 5 - decision_steps);
        EXPECT_EQ(obs->terminal, decision_steps == 5);
        if (obs->terminal) {
          EXPECT_LT(obs->reward, -50.0);
        }
      }
      if (const auto* s = std::get_if<EpisodeSummary>(&e)) {
        lengths.push_back(s->length);
        EXPECT_TRUE(s->terminal);
        EXPECT_EQ(s->decisions, 5);
      }
    }
  }
  // Decisions at steps 0, 2, 4, 6, 8: the fifth is spent on step 8, so every episode is 9 steps long.
  ASSERT_FALSE(lengths.empty());
  for (const int length : lengths) EXPECT_EQ(length, 9);
}

// A driver resumed from the checkpoint of a training episode's start steps on as the one saved:
// the same observations, rewards and episode summaries, evaluations included. From 600 steps
// the checkpoint falls after an evaluation run mid-episode (at 500); from 1000, an evaluation
// falls at the very step the episode ends, and runs before the checkpoint.
void expect_resumed_driver_steps_as_saved(std::uint64_t from) {
  SimDriver original = make_driver(1400, 500, 2);
  std::vector<SimEvent> events = original.start();
  std::optional<std::string> saved;
  std::vector<SimEvent> after_save, after_resume;
  const auto step_on = [](SimDriver& driver, std::vector<SimEvent>& events) {
    return driver.on_action(action_for(*last_actable(events)));
  };
  while (!original.finished()) {
    const Observation* next = last_actable(events);
    ASSERT_NE(next, nullptr);
    if (!saved && next->step == 0 && next->mode != ActMode::kEval && next->total_steps >= from) {
      ArchiveWriter out;
      original.save(out);
      saved = out.bytes();
      after_save.push_back(*next);
    }
    events = step_on(original, events);
    if (saved) after_save.insert(after_save.end(), events.begin(), events.end());
  }
  ASSERT_TRUE(saved);
  SimDriver resumed = make_driver(1400, 500, 2);
  ArchiveReader in(*saved, "sim");
  events = resumed.resume(in);
  EXPECT_TRUE(in.done());
  after_resume.insert(after_resume.end(), events.begin(), events.end());
  while (!resumed.finished()) {
    events = step_on(resumed, events);
    after_resume.insert(after_resume.end(), events.begin(), events.end());
  }
  ASSERT_EQ(after_resume.size(), after_save.size());
  for (std::size_t i = 0; i < after_save.size(); ++i) {
    if (const auto* a = std::get_if<Observation>(&after_save[i])) {
      const auto* b = std::get_if<Observation>(&after_resume[i]);
      ASSERT_NE(b, nullptr) << i;
      EXPECT_EQ(a->state, b->state) << i;
      EXPECT_EQ(a->episode, b->episode) << i;
      EXPECT_EQ(a->step, b->step) << i;
      EXPECT_EQ(a->reward, b->reward) << i;
      EXPECT_EQ(a->total_steps, b->total_steps) << i;
      EXPECT_EQ(a->mode, b->mode) << i;
    } else {
      const auto& x = std::get<EpisodeSummary>(after_save[i]);
      const auto* y = std::get_if<EpisodeSummary>(&after_resume[i]);
      ASSERT_NE(y, nullptr) << i;
      EXPECT_EQ(x.episode_return, y->episode_return) << i;
      EXPECT_EQ(x.episode, y->episode) << i;
    }
  }
}

TEST(SimDriver, AResumedDriverStepsAsTheOneSaved) {
  expect_resumed_driver_steps_as_saved(600);
  expect_resumed_driver_steps_as_saved(1000);
}

TEST(SimDriver, SavesOnlyAtATrainingEpisodesStart) {
  SimDriver driver = make_driver(1000, 500, 1);
  std::vector<SimEvent> events = driver.start();  // an evaluation episode first
  ArchiveWriter out;
  EXPECT_THROW(driver.save(out), InvalidInput);
}

}  // namespace tla

namespace tla {

// Two actor groups count the run's steps and episodes between them; only group 0 evaluates.
TEST(SimDriver, ActorGroupsShareTheRunsCountsAndOnlyTheFirstEvaluates) {
  const auto run_group = [](std::uint32_t group) {
    SimConfig c;
    c.seed = 3;
    c.total_steps = 450;
    c.start_steps = 100;
    c.eval_frequency = 200;
    c.eval_episodes = 1;
    c.actor_group = group;
    c.actor_groups = 2;
    SimDriver sim(std::make_unique<Pendulum>(), std::make_unique<Pendulum>(), c);
    std::vector<SimEvent> events = sim.start();
    std::vector<std::uint64_t> steps, episodes, eval_steps;
    while (!sim.finished()) {
      const Observation* o = last_actable(events);
      if (o == nullptr) {
        ADD_FAILURE() << "no observation to act on";
        break;
      }
      if (o->mode != ActMode::kEval) {
        steps.push_back(o->total_steps);
        EXPECT_EQ(o->mode, o->total_steps < 100 ? ActMode::kWarmup : ActMode::kExplore);
      }
      events = sim.on_action(action_for(*o));
      for (const auto& e : events) {
        if (const auto* s = std::get_if<EpisodeSummary>(&e)) {
          episodes.push_back(s->episode);
          if (s->evaluation) eval_steps.push_back(s->total_steps);
        }
      }
    }
    return std::make_tuple(steps, episodes, eval_steps);
  };
  const auto [steps0, episodes0, evals0] = run_group(0);
  const auto [steps1, episodes1, evals1] = run_group(1);
  ASSERT_EQ(steps0.size(), 225u);
  ASSERT_EQ(steps1.size(), 225u);
  for (std::size_t i = 0; i < steps0.size(); ++i) {
    EXPECT_EQ(steps0[i], 2 * i);
    EXPECT_EQ(steps1[i], 2 * i + 1);
  }
  for (const std::uint64_t e : episodes0) EXPECT_EQ(e % 2, 0u);
  for (const std::uint64_t e : episodes1) EXPECT_EQ(e % 2, 1u);
  // At the start, when the count passes 200 and 400, and at the end.
  EXPECT_EQ(evals0, (std::vector<std::uint64_t>{0, 200, 400, 450}));
  EXPECT_TRUE(evals1.empty());
  EXPECT_EQ(episodes1.size(), 1u);  // its 225 steps: one whole episode, and one it stops in
}

TEST(SimDriver, RejectsAnActorGroupOutsideTheRun) {
  SimConfig c;
  c.actor_group = 2;
  c.actor_groups = 2;
  EXPECT_THROW(SimDriver(std::make_unique<Pendulum>(), std::make_unique<Pendulum>(), c), InvalidInput);
}

}  // namespace tla
