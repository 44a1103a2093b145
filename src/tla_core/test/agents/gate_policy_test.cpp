#include "tla_core/agents/gate_policy.h"

#include <gtest/gtest.h>

#include <set>

namespace tla {
namespace {

Observation observation(std::uint64_t episode, ActMode mode, const Vector& state) {
  Observation obs;
  obs.episode = episode;
  obs.mode = mode;
  obs.state = state;
  return obs;
}

Mlp random_gate(int choices, std::uint64_t seed) {
  Rng rng(seed);
  Mlp gate({3 + 1, 8, choices}, OutputActivation::kLinear);
  gate.init_uniform(rng);
  return gate;
}

TEST(GatePolicy, InEvaluationItTakesTheBestOutputForTheStateAndTheHeldAction) {
  GatePolicy policy(0.5f, EpisodeRng(1, "switch"), 3);
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const Mlp gate = random_gate(3, seed);
    const Vector state = Vector::Constant(3, 0.1f * static_cast<float>(seed));
    const Vector held = Vector::Constant(1, -0.3f);
    Vector input(4);
    input << state, held;
    const Vector q = gate.forward(input);
    int best = 0;
    for (int i = 1; i < 3; ++i) {
      if (q[i] > q[best]) best = i;
    }
    const GateChoice choice = policy.choose(gate, observation(seed, ActMode::kEval, state), held);
    EXPECT_EQ(choice.choice, best);
    EXPECT_FALSE(choice.explored);
    EXPECT_EQ(choice.open, best == 1);
    EXPECT_EQ(choice.q_values, q);
  }
}

TEST(GatePolicy, ATieGoesToTheLowestOutputSoTlaKeepsTheSlowAction) {
  GatePolicy policy(0.0f, EpisodeRng(1, "switch"));
  const Mlp zeros({4, 8, 2}, OutputActivation::kLinear);  // every output 0
  const GateChoice choice = policy.choose(zeros, observation(0, ActMode::kExplore, Vector::Ones(3)), Vector::Ones(1));
  EXPECT_EQ(choice.choice, 0);
  EXPECT_FALSE(choice.open);
}

TEST(GatePolicy, TheWarmUpDrawsUniformlyWithoutTheNetwork) {
  GatePolicy policy(0.0f, EpisodeRng(2, "switch"), 3);
  const Mlp gate = random_gate(3, 5);
  std::set<int> seen;
  for (std::uint64_t episode = 0; episode < 60; ++episode) {
    const GateChoice choice = policy.choose(gate, observation(episode, ActMode::kWarmup, Vector::Zero(3)), Vector::Zero(1));
    EXPECT_TRUE(choice.explored);
    EXPECT_EQ(choice.q_values.size(), 0);
    seen.insert(choice.choice);
  }
  EXPECT_EQ(seen, (std::set<int>{0, 1, 2}));
}

TEST(GatePolicy, EpsilonDecidesHowOftenTrainingExploresAndTheStreamIsTheEpisodes) {
  const Mlp gate = random_gate(2, 7);
  GatePolicy always(1.0f, EpisodeRng(3, "switch"));
  GatePolicy never(0.0f, EpisodeRng(3, "switch"));
  GatePolicy again(1.0f, EpisodeRng(3, "switch"));
  for (std::uint64_t episode = 0; episode < 20; ++episode) {
    const Observation obs = observation(episode, ActMode::kExplore, Vector::Constant(3, 0.2f));
    const GateChoice explored = always.choose(gate, obs, Vector::Zero(1));
    EXPECT_TRUE(explored.explored);
    EXPECT_FALSE(never.choose(gate, obs, Vector::Zero(1)).explored);
    EXPECT_EQ(again.choose(gate, obs, Vector::Zero(1)).choice, explored.choice);  // same seed, same draws
  }
}

TEST(FixedEvaluationGate, EvaluationHoldsItsChoiceAndTrainingKeepsTheLearnedOne) {
  // One linear layer whose "open" output is the state's first entry: the learned gate opens on
  // the states with a positive one and keeps the slow action on the others.
  Mlp gate({3 + 1, 2}, OutputActivation::kLinear);
  gate.weight(0).setZero();
  gate.bias(0).setZero();
  gate.weight(0)(1, 0) = 1.0f;
  for (const bool open : {true, false}) {
    SCOPED_TRACE(open);
    FixedEvaluationGate fixed(std::make_unique<GatePolicy>(0.3f, EpisodeRng(4, "switch")), open);
    GatePolicy learned(0.3f, EpisodeRng(4, "switch"));
    int learned_open = 0;
    for (std::uint64_t episode = 0; episode < 40; ++episode) {
      const Vector state = Vector::Constant(3, 0.05f * (static_cast<float>(episode) - 19.5f));
      const Vector held = Vector::Constant(1, 0.2f);
      for (const ActMode mode : {ActMode::kWarmup, ActMode::kExplore, ActMode::kEval}) {
        const GateChoice want = learned.choose(gate, observation(episode, mode, state), held);
        const GateChoice got = fixed.choose(gate, observation(episode, mode, state), held);
        EXPECT_EQ(got.q_values, want.q_values);
        if (mode == ActMode::kEval) {
          learned_open += want.open;
          EXPECT_EQ(got.open, open);
          EXPECT_EQ(got.choice, open ? 1 : 0);
          EXPECT_FALSE(got.explored);
        } else {
          EXPECT_EQ(got.choice, want.choice);
          EXPECT_EQ(got.open, want.open);
          EXPECT_EQ(got.explored, want.explored);
        }
      }
    }
    // The learned gate opened on the 20 states with a positive first entry, so the held choice
    // overrode it both ways.
    EXPECT_EQ(learned_open, 20);
  }
}

}  // namespace
}  // namespace tla
