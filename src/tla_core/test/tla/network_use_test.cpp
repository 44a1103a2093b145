#include "tla_core/tla/network_use.h"

#include <gtest/gtest.h>

#include "tla_core/common/rng.h"
#include "tla_core/tla/switch.h"

namespace tla {
namespace {

Observation at(std::uint64_t episode, int step, ActMode mode = ActMode::kExplore) {
  Observation obs;
  obs.episode = episode;
  obs.step = step;
  obs.mode = mode;
  return obs;
}

// Runs the switch over episodes that end at random steps (mid-window too), the gate opening at
// random, and checks at every observation that the networks the learner would send cover what
// the switch's layers act with: exactly, but for the fast actor at a window start (its gate is
// chosen only then) and in a window whose gate the learner does not know yet.
void check_against_the_switch(Algorithm algorithm, int slow_period) {
  const Layers layers = layers_of(algorithm);
  TlaSwitch sw(window_period(algorithm, slow_period), MacCosts{10, 1});
  Rng rng(7);
  int window_starts = 0, open_steps = 0, closed_steps = 0;
  for (std::uint64_t episode = 0; episode < 40; ++episode) {
    const int length = 1 + static_cast<int>(rng.uniform_int(25));
    std::optional<bool> window_open;  // the window's gate, once a step of the window has passed
    for (int step = 0; step < length; ++step) {
      const Observation obs = at(episode, step);
      if (sw.window_due(obs)) window_open.reset();
      const NetworkUse predicted = networks_used_at(algorithm, slow_period, obs, window_open);
      NetworkUse used;
      if (sw.window_due(obs)) {
        const bool open = fixed_gate(algorithm) || (layers.gate && rng.uniform_int(2) == 1);
        sw.begin_window(obs, Vector::Zero(1), open && layers.fast);
        used.slow = layers.slow;
        used.gate = layers.gate;
        ++window_starts;
      }
      used.fast = sw.fast_active(obs);
      const Vector fast_action = Vector::Zero(1);
      const ExecutedAction executed = sw.execute(obs, used.fast ? &fast_action : nullptr);
      const bool window_start = used.slow || used.gate || (fixed_gate(algorithm) && used.fast);
      SCOPED_TRACE(to_string(algorithm) + " episode " + std::to_string(episode) + " step " + std::to_string(step));
      EXPECT_EQ(predicted.slow, used.slow);
      EXPECT_EQ(predicted.gate, used.gate);
      if (window_start || !window_open) {
        EXPECT_EQ(predicted.fast, layers.fast);
      } else {
        EXPECT_EQ(predicted.fast, used.fast);
        (used.fast ? open_steps : closed_steps) += 1;
      }
      // The learner hears of a step from its transition, which may come after the next
      // observation: sometimes it knows the window's gate one step later.
      if (rng.uniform_int(3) != 0) window_open = executed.fast;
    }
  }
  EXPECT_GT(window_starts, 40);
  if (algorithm == Algorithm::kTla) {
    EXPECT_GT(open_steps, 40);  // inside open windows and closed ones alike
    EXPECT_GT(closed_steps, 40);
  }
}

TEST(NetworkUse, CoversWhatTheSwitchsLayersActWith) {
  NetworkUse use;
  use |= NetworkUse{false, true, false};
  EXPECT_TRUE(use.gate && !use.slow && !use.fast);
  check_against_the_switch(Algorithm::kTla, 6);
  check_against_the_switch(Algorithm::kTd3, 6);
  check_against_the_switch(Algorithm::kTd3Ea, 6);
  check_against_the_switch(Algorithm::kTlaTabular, 3);
}

TEST(NetworkUse, AWindowOfUnknownGateCountsAsOpen) {
  EXPECT_TRUE(networks_used_at(Algorithm::kTla, 6, at(0, 4), std::nullopt).fast);
  EXPECT_FALSE(networks_used_at(Algorithm::kTla, 6, at(0, 4), false).fast);
  EXPECT_FALSE(networks_used_at(Algorithm::kTla, 6, at(0, 4), std::nullopt).slow);
}

TEST(NetworkUse, NothingActsOnWarmUpOrUnactedObservations) {
  EXPECT_FALSE(networks_used_at(Algorithm::kTla, 6, at(0, 0, ActMode::kWarmup), true).any());
  Observation last = at(0, 6);
  last.act = false;
  EXPECT_FALSE(networks_used_at(Algorithm::kTla, 6, last, true).any());
  const NetworkUse eval = networks_used_at(Algorithm::kTla, 6, at(3, 0, ActMode::kEval), std::nullopt);
  EXPECT_TRUE(eval.slow && eval.gate && eval.fast);
}

TEST(NetworkUse, TempoRlCountsEveryLayerAtEveryStep) {
  const NetworkUse use = networks_used_at(Algorithm::kTempoRl, 6, at(0, 4), false);
  EXPECT_FALSE(use.slow);  // TempoRL has no slow layer
  EXPECT_TRUE(use.gate && use.fast);
}

}  // namespace
}  // namespace tla
