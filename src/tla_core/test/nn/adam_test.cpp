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

}  // namespace tla
