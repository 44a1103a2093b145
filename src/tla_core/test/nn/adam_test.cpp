#include "tla_core/nn/adam.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tla {

// One weight, two steps, worked out by hand from Adam's update:
// m = b1 m + (1-b1) g; v = b2 v + (1-b2) g^2; p -= lr/(1-b1^t) * m / (sqrt(v)/sqrt(1-b2^t) + eps)
TEST(Adam, MatchesAHandComputedUpdate) {
  Mlp net({1, 1}, OutputActivation::kLinear);
  net.weight(0)(0, 0) = 0.5f;
  net.bias(0)[0] = 0.0f;
  Adam adam(net, AdamConfig{0.1f, 0.9f, 0.999f, 1e-8f});
  MlpGradients g = net.zero_gradients();

  g.weight[0](0, 0) = 2.0f;
  adam.step(net, g);
  // m = 0.2, v = 0.004; m_hat = 2, v_hat = 4 -> step = 0.1 * 2 / (2 + 1e-8)
  const double after_one = 0.5 - 0.1 * 2.0 / (2.0 + 1e-8);
  EXPECT_NEAR(net.weight(0)(0, 0), after_one, 1e-6);
  EXPECT_FLOAT_EQ(net.bias(0)[0], 0.0f);  // zero gradient: no move

  g.weight[0](0, 0) = -1.0f;
  adam.step(net, g);
  const double m = 0.9 * 0.2 + 0.1 * -1.0;          // 0.08
  const double v = 0.999 * 0.004 + 0.001 * 1.0;     // 0.004996
  const double step = 0.1 / (1 - 0.81) * m / (std::sqrt(v) / std::sqrt(1 - 0.998001) + 1e-8);
  EXPECT_NEAR(net.weight(0)(0, 0), after_one - step, 1e-6);
  EXPECT_EQ(adam.steps(), 2);
}

// With beta2 = 0.1, sqrt(1 - beta2^t) rounds to 1 in float from step 8 on, where the step
// leaves out its division: the update must follow the formula on both sides of that.
TEST(Adam, FollowsTheFormulaOnceTheSecondBiasCorrectionRoundsToOne) {
  Mlp net({1, 1}, OutputActivation::kLinear);
  net.weight(0)(0, 0) = 0.5f;
  net.bias(0)[0] = -0.25f;
  const AdamConfig config{0.01f, 0.9f, 0.1f, 1e-8f};
  Adam adam(net, config);
  MlpGradients g = net.zero_gradients();
  double weight = 0.5, m = 0.0, v = 0.0;
  int steps_after_rounding = 0;
  for (int t = 1; t <= 14; ++t) {
    const double grad = (t % 3 == 0 ? -1.0 : 0.5) * t;
    g.weight[0](0, 0) = static_cast<float>(grad);
    adam.step(net, g);
    m = 0.9 * m + 0.1 * grad;
    v = 0.1 * v + 0.9 * grad * grad;
    const double bias_correction2 = 1.0 - std::pow(0.1, t);
    weight -= 0.01 / (1.0 - std::pow(0.9, t)) * m / (std::sqrt(v) / std::sqrt(bias_correction2) + 1e-8);
    EXPECT_NEAR(net.weight(0)(0, 0), weight, 1e-5 * std::abs(weight) + 1e-6) << "step " << t;
    if (static_cast<float>(std::sqrt(bias_correction2)) == 1.0f) ++steps_after_rounding;
  }
  EXPECT_EQ(steps_after_rounding, 7);  // steps 8 to 14 ran without the division
  EXPECT_EQ(net.bias(0)[0], -0.25f);
}

}  // namespace tla
