#include "tla_core/agents/actor_policy.h"

#include <gtest/gtest.h>

namespace tla {
namespace {

Observation observation(std::uint64_t episode, ActMode mode) {
  Observation obs;
  obs.episode = episode;
  obs.mode = mode;
  obs.state = Vector::Constant(3, 0.4f);
  return obs;
}

Mlp actor() {
  Rng rng(11);
  Mlp network({3, 8, 2}, OutputActivation::kTanh, 2.0f);
  network.init_uniform(rng);
  return network;
}

TEST(ActorPolicy, EvaluationActsWithTheActorAloneAndTrainingAddsBoundedNoise) {
  const Mlp network = actor();
  ActorPolicy policy(2, 2.0f, 0.5f, EpisodeRng(1, "fast_policy"));
  const Vector greedy = network.forward(observation(0, ActMode::kEval).state);
  EXPECT_EQ(policy.act(network, observation(0, ActMode::kEval)), greedy);
  bool differs = false;
  for (std::uint64_t episode = 0; episode < 20; ++episode) {
    const Vector noisy = policy.act(network, observation(episode, ActMode::kExplore));
    EXPECT_LE(noisy.cwiseAbs().maxCoeff(), 2.0f);
    differs = differs || noisy != greedy;
  }
  EXPECT_TRUE(differs);
  EXPECT_EQ(policy.passes(), 21u);
}

TEST(ActorPolicy, TheWarmUpDrawsUniformlyWithinTheBoundsAndRunsNoPass) {
  const Mlp network = actor();
  ActorPolicy policy(2, 2.0f, 0.1f, EpisodeRng(2, "slow_policy"));
  float low = 0.0f, high = 0.0f;
  for (std::uint64_t episode = 0; episode < 200; ++episode) {
    const Vector action = policy.act(network, observation(episode, ActMode::kWarmup));
    ASSERT_EQ(action.size(), 2);
    low = std::min(low, action.minCoeff());
    high = std::max(high, action.maxCoeff());
  }
  EXPECT_GE(low, -2.0f);
  EXPECT_LE(high, 2.0f);
  EXPECT_LT(low, -1.5f);  // the whole range, not the actor's
  EXPECT_GT(high, 1.5f);
  EXPECT_EQ(policy.passes(), 0u);
}

}  // namespace
}  // namespace tla
