#include "tla_core/tla/algorithm.h"

#include <gtest/gtest.h>

#include "tla_core/common/error.h"
#include "tla_core/run/trainer.h"

namespace tla {
namespace {

// One 200-step training episode and one evaluation episode of Pendulum with 16-16 networks.
TrainResult run(const std::string& algo) {
  const TrainConfig config = resolve_config("", {"algo=" + algo, "steps=200", "start_steps=100", "eval_frequency=0",
                                                 "eval_episodes=1", "hidden=[16,16]", "batch_size=16"});
  Trainer trainer(config, "");
  return trainer.run([](const std::string&) {});
}

// Actor 3 -> 16 -> 16 -> 1: 3·16 + 16·16 + 16·1 = 320 MACs per pass.
constexpr std::uint64_t kActorMacs = 320;

TEST(Algorithm, NamesAndLayers) {
  EXPECT_EQ(algorithm_from_string("td3"), Algorithm::kTd3);
  EXPECT_EQ(to_string(algorithm_from_string("td3_ea")), "td3_ea");
  try {
    algorithm_from_string("ppo");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("expected one of tla, td3, td3_ea, temporl"), std::string::npos);
  }
  EXPECT_FALSE(layers_of(Algorithm::kTd3).slow);
  EXPECT_FALSE(layers_of(Algorithm::kTd3Ea).fast);
  EXPECT_EQ(window_period(Algorithm::kTd3, 6), 1);
  EXPECT_EQ(window_period(Algorithm::kTd3Ea, 6), 6);
  EXPECT_FALSE(layers_of(Algorithm::kTempoRl).slow);
  EXPECT_TRUE(gate_chooses_repeat(Algorithm::kTempoRl));
  EXPECT_FALSE(gate_chooses_repeat(Algorithm::kTla));
}

TEST(Algorithm, Td3DecidesEveryStepWithTheActorAlone) {
  for (const EpisodeSummary& e : run("td3").episodes) {
    EXPECT_EQ(e.length, 200);
    EXPECT_EQ(e.decisions, 200);
    EXPECT_EQ(e.fast_steps, 200);
    EXPECT_EQ(e.macs, 200 * kActorMacs);
  }
}

TEST(Algorithm, Td3EaDecidesOncePerWindowWithTheActorAlone) {
  // ceil(200 / 6) = 34 windows, each one slow actor pass; the fast layer never acts.
  for (const EpisodeSummary& e : run("td3_ea").episodes) {
    EXPECT_EQ(e.decisions, 34);
    EXPECT_EQ(e.fast_steps, 0);
    EXPECT_EQ(e.macs, 34 * kActorMacs);
  }
}

TEST(Algorithm, TempoRlPaysTheActorAndTheRepeatNetworkOncePerDecision) {
  // Repeat network (3 + 1) -> 16 -> 16 -> 6 (J = slow_period = 6): 4·16 + 16·16 + 16·6 = 416 MACs.
  const TrainResult result = run("temporl");
  ASSERT_EQ(result.episodes.size(), 3u);  // evaluation, training, evaluation
  for (const EpisodeSummary& e : result.episodes) {
    EXPECT_EQ(e.length, 200);
    EXPECT_GE(e.decisions, 34);  // repetitions of at most 6 steps
    EXPECT_LE(e.decisions, 200);
    EXPECT_EQ(e.macs, static_cast<std::uint64_t>(e.decisions) * (kActorMacs + 416));
  }
  // The warm-up episode draws repeat lengths uniformly from 1..6: neither extreme.
  EXPECT_GT(result.episodes[1].decisions, 34);
  EXPECT_LT(result.episodes[1].decisions, 200);
}

TEST(Algorithm, TempoRlLearnsTheActionPolicyFromEveryStepAndTheRepeatsFromSubSegments) {
  const TrainConfig config = resolve_config("", {"algo=temporl", "steps=300", "start_steps=100", "eval_frequency=0",
                                                 "eval_episodes=1", "hidden=[16,16]", "batch_size=16"});
  Trainer trainer(config, "");
  const std::vector<float> gate_before = trainer.learner().gate_network().parameters();
  trainer.run([](const std::string&) {});
  EXPECT_EQ(trainer.learner().stored().fast, 300u);
  EXPECT_EQ(trainer.learner().stored().slow, 0u);
  // n (n + 1) / 2 >= n sub-segments per repetition, more as soon as one repeats.
  EXPECT_GT(trainer.learner().stored().gate, 300u);
  EXPECT_NE(trainer.learner().gate_network().parameters(), gate_before);
  EXPECT_EQ(trainer.learner().gate_network().layer_sizes().back(), 6);
}

TEST(Algorithm, OnlyTheAlgorithmsAgentsLearn) {
  const TrainConfig config = resolve_config("", {"algo=td3", "steps=300", "start_steps=100", "eval_frequency=0",
                                                 "eval_episodes=1", "hidden=[16,16]", "batch_size=16"});
  Trainer trainer(config, "");
  const std::vector<float> slow_before = trainer.learner().slow_actor().parameters();
  const std::vector<float> fast_before = trainer.learner().fast_actor().parameters();
  trainer.run([](const std::string&) {});
  EXPECT_EQ(trainer.learner().slow_actor().parameters(), slow_before);
  EXPECT_NE(trainer.learner().fast_actor().parameters(), fast_before);
  EXPECT_EQ(trainer.learner().stored().slow, 0u);
}

}  // namespace
}  // namespace tla
