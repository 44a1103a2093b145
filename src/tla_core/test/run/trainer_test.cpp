#include "tla_core/run/trainer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tla_core/common/durable_file.h"
#include "tla_core/common/error.h"

namespace tla {
namespace {

TrainConfig small_config(std::uint64_t seed) {
  TrainConfig c = resolve_config("", {"steps=700", "start_steps=300", "eval_frequency=350", "eval_episodes=2",
                                      "hidden=[16,16]", "batch_size=16"});
  c.seed = seed;
  return c;
}

}  // namespace

TEST(Trainer, SameSeedReproducesAndAnotherSeedDiffers) {
  const auto quiet = [](const std::string&) {};
  Trainer a(small_config(1), "");
  Trainer b(small_config(1), "");
  Trainer c(small_config(2), "");
  const TrainResult ra = a.run(quiet);
  const TrainResult rb = b.run(quiet);
  const TrainResult rc = c.run(quiet);
  ASSERT_EQ(ra.episodes.size(), rb.episodes.size());
  for (std::size_t i = 0; i < ra.episodes.size(); ++i) {
    EXPECT_EQ(ra.episodes[i].episode_return, rb.episodes[i].episode_return);
    EXPECT_EQ(ra.episodes[i].decisions, rb.episodes[i].decisions);
  }
  EXPECT_EQ(a.learner().gate_network().parameters(), b.learner().gate_network().parameters());
  EXPECT_NE(ra.episodes.front().episode_return, rc.episodes.front().episode_return);
  // Evaluations at 0, 350 and 700 steps; 400 updates.
  ASSERT_EQ(ra.evaluations.size(), 3u);
  EXPECT_EQ(ra.evaluations.back().total_steps, 700u);
  EXPECT_EQ(ra.learner.updates, 400u);
  EXPECT_EQ(ra.learner.transitions, 700u);
}

TEST(Trainer, EpisodesCountDecisionsOfTheTlaSchedule) {
  Trainer trainer(small_config(3), "");
  const TrainResult r = trainer.run([](const std::string&) {});
  int with_fast = 0;
  for (const auto& e : r.episodes) {
    // 200-step Pendulum episodes with tau = 6: 34 windows, the last one 2 steps long.
    ASSERT_EQ(e.length, 200);
    EXPECT_EQ(e.slow_steps, 34);
    // decisions = windows kept slow + steps the fast policy acted.
    const int closed = e.decisions - e.fast_steps;
    const int open = 34 - closed;
    ASSERT_GE(closed, 0);
    EXPECT_TRUE(e.fast_steps == 6 * open || e.fast_steps == 6 * open - 4) << e.fast_steps << " " << open;
    with_fast += e.fast_steps > 0;
  }
  EXPECT_GT(with_fast, 0);  // warm-up opens the gate at random
}

TEST(Trainer, TheStepHookSeesEveryStepActedOnWithItsActionAndEnv) {
  TrainConfig config = small_config(4);
  config.steps = 0;  // an evaluation only: two 200-step episodes
  Trainer trainer(config, "");
  std::vector<int> steps;
  int fast = 0;
  trainer.set_step_hook([&](const Observation& obs, const ExecutedAction& action, const Env& env) {
    EXPECT_EQ(obs.mode, ActMode::kEval);
    EXPECT_EQ(action.step, obs.step);
    EXPECT_EQ(env.name(), "Pendulum-v1");
    steps.push_back(obs.step);
    fast += action.fast;
  });
  const TrainResult r = trainer.run([](const std::string&) {});
  ASSERT_EQ(steps.size(), 400u);
  EXPECT_EQ(steps[0], 0);
  EXPECT_EQ(steps[199], 199);
  EXPECT_EQ(steps[200], 0);
  ASSERT_EQ(r.episodes.size(), 2u);
  EXPECT_EQ(fast, r.episodes[0].fast_steps + r.episodes[1].fast_steps);
}



// Each step's updates spread over two threads change nothing: same episodes, same weights, for
// every algorithm's split (TLA: the slow TD3 split, the fast TD3 beside it but for half of its
// target actions, the gate after the slow TD3, or before its last phase when the targets stay; TD3
// and TD3-EA: the one TD3 split; TempoRL: the repeat network beside the fast TD3).
TEST(Trainer, ParallelUpdatesGiveTheSameRunBitForBit) {
  const auto quiet = [](const std::string&) {};
  for (const std::string algo : {"tla", "td3", "td3_ea", "temporl"}) {
    SCOPED_TRACE(algo);
    TrainConfig parallel = resolve_config("", {"algo=" + algo, "steps=700", "start_steps=300", "eval_frequency=350",
                                               "eval_episodes=2", "hidden=[16,16]", "batch_size=16",
                                               "parallel_updates=true"});
    TrainConfig sequential = parallel;
    sequential.parallel_updates = false;
    Trainer a(parallel, "");
    Trainer b(sequential, "");
    const TrainResult ra = a.run(quiet);
    const TrainResult rb = b.run(quiet);
    ASSERT_EQ(ra.episodes.size(), rb.episodes.size());
    for (std::size_t i = 0; i < ra.episodes.size(); ++i) EXPECT_EQ(ra.episodes[i].episode_return, rb.episodes[i].episode_return);
    EXPECT_EQ(a.learner().fast_actor().parameters(), b.learner().fast_actor().parameters());
    EXPECT_EQ(a.learner().slow_actor().parameters(), b.learner().slow_actor().parameters());
    EXPECT_EQ(a.learner().gate_network().parameters(), b.learner().gate_network().parameters());
    EXPECT_EQ(ra.learner.updates, 400u);
  }
}

// A run evaluated again from its saved weights (tla_train --eval-only) reproduces its final
// evaluation: same env seed, same deterministic policies.
TEST(Trainer, SavedWeightsReproduceTheFinalEvaluation) {
  const std::string dir = ::testing::TempDir() + "/tla_trainer_eval_only";
  const TrainConfig config = resolve_config("", {"steps=400", "start_steps=100", "eval_frequency=0", "eval_episodes=2",
                                                 "hidden=[16,16]", "batch_size=16"});
  const TrainResult trained = Trainer(config, dir).run([](const std::string&) {});
  const TrainResult evaluated = evaluate_saved_weights(dir, {});
  ASSERT_EQ(evaluated.evaluations.size(), 1u);
  EXPECT_EQ(evaluated.evaluations.back().return_mean, trained.evaluations.back().return_mean);
  EXPECT_EQ(evaluated.evaluations.back().decisions, trained.evaluations.back().decisions);
  EXPECT_EQ(evaluate_saved_weights(dir, {"eval_episodes=3"}).episodes.size(), 3u);
  // An asynchronous run of several actor groups is evaluated the same way: one group, no clock.
  const std::string async_dir = ::testing::TempDir() + "/tla_trainer_eval_only_async";
  std::filesystem::remove_all(async_dir);
  std::filesystem::create_directories(async_dir);
  std::filesystem::copy(dir + "/weights", async_dir + "/weights", std::filesystem::copy_options::recursive);
  std::ofstream(async_dir + "/config.yaml")
      << resolve_config(dir + "/config.yaml",
                        {"sync=false", "actor_groups=2", "actor_group=1", "time_scale=10", "parallel_updates=true"})
             .to_yaml();
  const TrainResult async_evaluated = evaluate_saved_weights(async_dir, {});
  ASSERT_EQ(async_evaluated.episodes.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(async_evaluated.episodes[i].episode_return, evaluated.episodes[i].episode_return) << i;
  }
  EXPECT_THROW(evaluate_saved_weights(::testing::TempDir() + "/tla_trainer_eval_only_none", {}), InvalidInput);
  // A key the evaluation sets itself is refused, not ignored (steps=N used to mean training).
  for (const std::string assignment : {"steps=1000", "replay_capacity:=10", "sync=false", "actor_group=1"}) {
    try {
      evaluate_saved_weights(dir, {assignment});
      ADD_FAILURE() << assignment << " was accepted";
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find("override '" + assignment + "'"), std::string::npos) << e.what();
    }
  }
  // The same in process, from the networks (a restarted asynchronous learner's final evaluation).
  Trainer evaluator(resolve_config(dir + "/config.yaml", {"steps=0", "replay_capacity=1"}), "");
  evaluator.load_weights(dir + "/weights");
  EXPECT_THROW(evaluator.load_weights(dir + "/missing"), InvalidInput);
  const Learner& learner = evaluator.learner();
  const std::vector<EpisodeSummary> episodes =
      evaluate_networks(config, learner.slow_actor(), learner.fast_actor(), learner.gate_network());
  ASSERT_EQ(episodes.size(), 2u);
  const std::vector<EpisodeSummary> final_episodes(trained.episodes.end() - 2, trained.episodes.end());
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_TRUE(final_episodes[i].evaluation);
    EXPECT_EQ(episodes[i].episode_return, final_episodes[i].episode_return) << i;
    EXPECT_EQ(episodes[i].length, final_episodes[i].length) << i;
  }
}



// eval_gate holds TLA's gate open or closed in the evaluation of saved weights, and leaves
// training as it was: the fast layer acts at every step, or the slow action holds every window.
TEST(Trainer, AnEvaluationGateHeldOpenOrClosedRunsOneLayerAlone) {
  const std::string dir = ::testing::TempDir() + "/tla_trainer_eval_gate";
  const std::vector<std::string> keys{"steps=400", "start_steps=100", "eval_frequency=200", "eval_episodes=2",
                                      "hidden=[16,16]", "batch_size=16"};
  Trainer trainer(resolve_config("", keys), dir);
  const TrainResult trained = trainer.run([](const std::string&) {});
  std::vector<std::string> open_keys = keys;
  open_keys.push_back("eval_gate=open");
  Trainer open_trainer(resolve_config("", open_keys), "");
  const TrainResult trained_open = open_trainer.run([](const std::string&) {});
  std::size_t training_episodes = 0;
  for (std::size_t i = 0; i < trained.episodes.size(); ++i) {
    if (trained.episodes[i].evaluation) continue;
    ++training_episodes;
    EXPECT_EQ(trained_open.episodes[i].episode_return, trained.episodes[i].episode_return) << i;
  }
  EXPECT_GT(training_episodes, 0u);
  EXPECT_EQ(open_trainer.learner().gate_network().parameters(), trainer.learner().gate_network().parameters());

  const int slow_period = resolve_config("", keys).slow_period;
  for (const EpisodeSummary& episode : evaluate_saved_weights(dir, {"eval_gate=open"}).episodes) {
    EXPECT_EQ(episode.fast_steps, episode.length);
    EXPECT_EQ(episode.decisions, episode.length);
  }
  for (const EpisodeSummary& episode : evaluate_saved_weights(dir, {"eval_gate=closed"}).episodes) {
    EXPECT_EQ(episode.fast_steps, 0);
    EXPECT_EQ(episode.decisions, (episode.length + slow_period - 1) / slow_period);
  }
  // The learned gate's evaluation is the run's own.
  const TrainResult learned = evaluate_saved_weights(dir, {"eval_gate=learned"});
  EXPECT_EQ(learned.evaluations.back().return_mean, trained.evaluations.back().return_mean);
}

// A checkpoint's weights (evaluate_saved_weights' weights_dir) are the ones its step's evaluation
// ran with: evaluated again, they give that evaluation, not the final one.
TEST(Trainer, ACheckpointsWeightsReproduceItsStepsEvaluation) {
  const std::string dir = ::testing::TempDir() + "/tla_trainer_eval_checkpoint";
  std::filesystem::remove_all(dir);
  const TrainConfig config = resolve_config("", {"steps=600", "start_steps=100", "eval_frequency=200", "eval_episodes=2",
                                                 "hidden=[16,16]", "batch_size=16"});
  const TrainResult trained = Trainer(config, dir).run([](const std::string&) {});
  ASSERT_EQ(trained.evaluations.size(), 4u);  // at 0, 200, 400 and 600 steps
  const EvaluationResult& at_400 = trained.evaluations[2];
  ASSERT_EQ(at_400.total_steps, 400u);
  ASSERT_NE(at_400.return_mean, trained.evaluations.back().return_mean);
  const EvaluationResult again = evaluate_saved_weights(dir, {}, dir + "/checkpoints/step_400").evaluations.back();
  EXPECT_EQ(again.return_mean, at_400.return_mean);
  EXPECT_EQ(again.decisions, at_400.decisions);
  EXPECT_THROW(evaluate_saved_weights(dir, {}, dir + "/checkpoints/step_401"), InvalidInput);
}

// A run written into the directory of an earlier run replaces its curve instead of appending
// to it (a spliced progress.csv had two evaluations at step 0).
TEST(Trainer, ARerunReplacesTheProgressOfTheEarlierRun) {
  const std::string dir = ::testing::TempDir() + "/tla_trainer_rerun";
  const TrainConfig config = resolve_config("", {"steps=300", "start_steps=100", "eval_frequency=150", "eval_episodes=1",
                                                 "hidden=[8,8]", "batch_size=8"});
  Trainer(config, dir).run([](const std::string&) {});
  Trainer(config, dir).run([](const std::string&) {});
  std::ifstream progress(dir + "/progress.csv");
  int lines = 0;
  for (std::string line; std::getline(progress, line);) ++lines;
  EXPECT_EQ(lines, 1 + 3);  // header, evaluations at 0, 150 and 300 steps
}

}  // namespace tla

namespace tla {
namespace {

// The asynchronous mode: every step reaches the learner, which keeps to its budget, and the
// final weights are the ones the final evaluation acted with.
TEST(TrainerAsync, EveryStepIsStoredTheLearnerKeepsItsBudgetAndTheSavedWeightsAreTheEvaluated) {
  const std::string dir = (std::filesystem::temp_directory_path() / "tla_trainer_async").string();
  std::filesystem::remove_all(dir);
  TrainConfig config = small_config(3);
  config.sync = false;
  config.updates_per_step = 2.0;
  config.time_scale = 100.0;  // Pendulum's 20 Hz at 2 kHz
  Trainer trainer(config, dir);
  std::vector<std::string> lines;
  const TrainResult result = trainer.run([&](const std::string& line) { lines.push_back(line); });
  ASSERT_TRUE(result.async);
  EXPECT_EQ(result.async->transitions, 700u);
  EXPECT_EQ(result.async->dropped, 0u);
  EXPECT_EQ(result.async->lag.count(), 700u);
  EXPECT_LE(result.async->updates, 2u * (700 - 300));
  EXPECT_LE(result.async->update_to_data, 2.0);
  ASSERT_EQ(result.evaluations.size(), 3u);
  EXPECT_EQ(result.evaluations.back().total_steps, 700u);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back().rfind("async: ", 0), 0u) << lines.back();
  // The evaluation's weights: the run's checkpoints/step_700 and its final weights agree.
  EXPECT_EQ(read_file(dir + "/weights/gate.bin"), read_file(dir + "/checkpoints/step_700/gate.bin"));
  std::filesystem::remove_all(dir);
}

TEST(TrainerAsync, BadOptionsAndTheTabularAgentsAreRejectedByName) {
  const auto rejects = [](const std::vector<std::string>& overrides, const std::string& field) {
    std::vector<std::string> all = {"steps=100", "sync=false"};
    all.insert(all.end(), overrides.begin(), overrides.end());
    try {
      resolve_config("", all);
      ADD_FAILURE() << "accepted; expected an error naming " << field;
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  rejects({"updates_per_step=0"}, "updates_per_step");
  rejects({"updates_per_step=nan"}, "updates_per_step");
  rejects({"time_scale=0"}, "time_scale");
  rejects({"control_rate=-5"}, "control_rate");
  rejects({"env=Gridworld-Straight", "algo=q"}, "tabular");
}

// A run that stops at a checkpoint's write (a crash there) goes on from the one before and ends
// with every evaluation once.
TEST(TrainerAsync, ARunStoppedMidwayGoesOnFromItsCheckpointAndFinishes) {
  const std::string dir = (std::filesystem::temp_directory_path() / "tla_trainer_async_resume").string();
  std::filesystem::remove_all(dir);
  TrainConfig config = small_config(0);
  config.sync = false;
  config.time_scale = 100.0;
  config.checkpoint_every = 200;
  const auto quiet = [](const std::string&) {};
  {
    Trainer trainer(config, dir);
    trainer.set_checkpoint_hook([](std::uint64_t step, const char*) {
      if (step >= 400) throw InvalidInput("stopped at the checkpoint of " + std::to_string(step) + " steps");
    });
    EXPECT_THROW(trainer.run(quiet), InvalidInput);
  }
  Trainer again(config, dir);
  std::vector<std::string> lines;
  ASSERT_TRUE(again.resume([&](const std::string& line) { lines.push_back(line); }));
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines.back().find("resume: from"), std::string::npos) << lines.back();
  // The checkpoint at 200 steps, Pendulum's first episode end after checkpoint_every.
  EXPECT_NE(lines.back().find("(200 training steps, 1 evaluations)"), std::string::npos) << lines.back();
  EXPECT_EQ(again.learner().stats().transitions, 200u);
  const TrainResult result = again.run(quiet);
  ASSERT_TRUE(result.async);
  EXPECT_EQ(result.learner.transitions, 700u);  // the checkpoint's and the rest's, none twice
  ASSERT_EQ(result.evaluations.size(), 3u);
  EXPECT_EQ(result.evaluations[0].total_steps, 0u);
  EXPECT_EQ(result.evaluations[1].total_steps, 350u);
  EXPECT_EQ(result.evaluations[2].total_steps, 700u);
  EXPECT_TRUE(std::filesystem::exists(dir + "/final_evaluation.txt"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tla
