#include "tla_ros/conversions.h"

#include <gtest/gtest.h>

#include <limits>

#include "tla_core/common/error.h"

namespace tla_ros {

TEST(Conversions, ObservationRoundTrip) {
  tla::Observation obs;
  obs.episode = 12;
  obs.step = 7;
  obs.state = tla::Vector::Constant(3, 0.25f);
  obs.reward = -1.5;
  obs.truncated = true;
  obs.mode = tla::ActMode::kEval;
  obs.act = false;
  obs.total_steps = 99;
  obs.weights_version = 42;
  const tla::Observation back = from_msg(to_msg(obs), 3);
  EXPECT_EQ(back.episode, 12u);
  EXPECT_EQ(back.step, 7);
  EXPECT_EQ(back.state, obs.state);
  EXPECT_EQ(back.reward, -1.5);
  EXPECT_TRUE(back.truncated);
  EXPECT_EQ(back.mode, tla::ActMode::kEval);
  EXPECT_FALSE(back.act);
  EXPECT_EQ(back.weights_version, 42u);
  EXPECT_THROW(from_msg(to_msg(obs), 4), tla::InvalidInput);
  tla_msgs::Observation bad_mode = to_msg(obs);
  bad_mode.mode = 7;
  EXPECT_THROW(from_msg(bad_mode, 3), tla::InvalidInput);
}

TEST(Conversions, ActionIsCheckedForSizeAndFiniteness) {
  tla::ExecutedAction a;
  a.episode = 1;
  a.step = 2;
  a.action = tla::Vector::Constant(1, 0.5f);
  a.fast = true;
  a.decision = true;
  a.window_start = true;
  a.macs = 123;
  const tla::ExecutedAction back = from_msg(to_msg(a, 5), 1);
  EXPECT_TRUE(back.fast);
  EXPECT_TRUE(back.decision);
  EXPECT_TRUE(back.window_start);
  EXPECT_EQ(back.macs, 123u);
  tla_msgs::Action msg = to_msg(a, 5);
  EXPECT_EQ(msg.policy_version, 5u);
  msg.action = {std::numeric_limits<float>::quiet_NaN()};
  try {
    from_msg(msg, 1);
    FAIL();
  } catch (const tla::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("action[0]: expected a finite number"), std::string::npos);
  }
  msg.action = {0.1f, 0.2f};
  EXPECT_THROW(from_msg(msg, 1), tla::InvalidInput);
}

TEST(Conversions, WeightsRoundTripExactlyAndShapesAreChecked) {
  tla::Rng rng(1);
  tla::Mlp net({3, 5, 1}, tla::OutputActivation::kTanh, 2.0f);
  net.init_uniform(rng);
  const tla_msgs::PolicyWeights msg = to_msg(net, "slow", 7, 8);
  EXPECT_EQ(msg.layer_sizes, (std::vector<std::uint32_t>{3, 5, 1}));
  EXPECT_EQ(msg.version, 7u);
  EXPECT_EQ(current_through(msg), 8u);
  tla::Mlp copy({3, 5, 1}, tla::OutputActivation::kTanh, 2.0f);
  load_weights(msg, copy);
  EXPECT_EQ(copy.parameters(), net.parameters());
  tla::Mlp other({3, 6, 1}, tla::OutputActivation::kTanh, 2.0f);
  EXPECT_THROW(load_weights(msg, other), tla::InvalidInput);
}

TEST(Conversions, WeightsWithoutValidThroughAreCurrentForTheirOwnVersion) {
  tla_msgs::PolicyWeights msg;  // as `rostopic pub` leaves it, or a publisher that predates the field
  msg.version = 12;
  EXPECT_EQ(current_through(msg), 12u);
  msg.valid_through = 13;
  EXPECT_EQ(current_through(msg), 13u);
}

TEST(Conversions, WeightsAreCheckedWithoutLoading) {
  tla::Rng rng(1);
  tla::Mlp net({3, 5, 1}, tla::OutputActivation::kTanh, 2.0f);
  net.init_uniform(rng);
  tla::Mlp target({3, 5, 1}, tla::OutputActivation::kTanh, 2.0f);
  const std::vector<float> before = target.parameters();
  tla_msgs::PolicyWeights msg = to_msg(net, "fast", 3, 3);
  check_weights(msg, target);
  EXPECT_EQ(target.parameters(), before);  // checked, not loaded

  const auto rejection = [&](const tla_msgs::PolicyWeights& bad) {
    try {
      check_weights(bad, target);
    } catch (const tla::InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  tla_msgs::PolicyWeights nan = msg;
  nan.parameters[17] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(rejection(nan), "parameters[17]: expected a finite number");
  tla_msgs::PolicyWeights short_of_one = msg;
  short_of_one.parameters.pop_back();
  EXPECT_EQ(rejection(short_of_one), "parameters: expected 26 floats, got 25");
  tla_msgs::PolicyWeights wider = to_msg(tla::Mlp({3, 6, 1}, tla::OutputActivation::kTanh, 2.0f), "fast", 3, 3);
  EXPECT_EQ(rejection(wider), "layer_sizes: expected 3x5x1 for agent 'fast'");
}

TEST(Conversions, TransitionRoundTrip) {
  tla::StepRecord r;
  r.episode = 3;
  r.step = 4;
  r.total_step = 100;
  r.state = tla::Vector::Constant(3, 1.0f);
  r.slow_action = tla::Vector::Constant(1, 0.5f);
  r.gate = false;
  r.action = r.slow_action;
  r.reward = -0.75;
  r.next_state = tla::Vector::Constant(3, 2.0f);
  r.terminal = true;
  const tla::StepRecord back = from_msg(to_msg(r));
  EXPECT_EQ(back.total_step, 100u);
  EXPECT_EQ(back.fast_action.size(), 0);
  EXPECT_EQ(back.next_state, r.next_state);
  EXPECT_TRUE(back.terminal);
}

}  // namespace tla_ros
