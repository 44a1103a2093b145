#include "tla_core/nn/mlp.h"

#include <gtest/gtest.h>

#include "tla_core/common/error.h"

namespace tla {
namespace {

// Which hidden units are active: a finite difference is only valid if it does not change this.
std::vector<bool> relu_pattern(const Mlp& net, const Matrix& x) {
  Mlp::Trace trace;
  net.forward(x, trace);
  std::vector<bool> pattern;
  for (std::size_t l = 1; l < trace.inputs.size(); ++l) {
    for (Eigen::Index i = 0; i < trace.inputs[l].size(); ++i) pattern.push_back(trace.inputs[l].data()[i] > 0.0f);
  }
  return pattern;
}

// Loss = sum(c .* y) for fixed c, so dL/dy = c.
double loss(const Mlp& net, const Matrix& x, const Matrix& c) {
  return static_cast<double>((net.forward(x).array() * c.array()).sum());
}

void check_gradients(const std::vector<int>& sizes, OutputActivation output) {
  Rng rng(5);
  Mlp net(sizes, output, 2.0f);
  net.init_uniform(rng);
  Matrix x = Matrix::Random(sizes.front(), 7);
  Matrix c = Matrix::Random(sizes.back(), 7);
  Mlp::Trace trace;
  net.forward(x, trace);
  MlpGradients grads = net.zero_gradients();
  Matrix input_grad;
  net.backward(trace, c, &grads, &input_grad);

  const float h = 1e-3f;
  const std::vector<bool> pattern = relu_pattern(net, x);
  int checked = 0, skipped = 0;
  // Central difference of the loss; skipped (and counted) where it crosses a ReLU kink.
  const auto numeric_or_skip = [&](const Mlp& plus, const Mlp& minus, const Matrix& xp, const Matrix& xm,
                                   double* numeric) {
    if (relu_pattern(plus, xp) != pattern || relu_pattern(minus, xm) != pattern) {
      ++skipped;
      return false;
    }
    ++checked;
    *numeric = (loss(plus, xp, c) - loss(minus, xm, c)) / (2 * h);
    return true;
  };
  for (int l = 0; l < net.layer_count(); ++l) {
    for (Eigen::Index i = 0; i < net.weight(l).size(); i += 3) {
      Mlp plus = net, minus = net;
      plus.weight(l).data()[i] += h;
      minus.weight(l).data()[i] -= h;
      double numeric = 0;
      if (!numeric_or_skip(plus, minus, x, x, &numeric)) continue;
      EXPECT_NEAR(grads.weight[l].data()[i], numeric, 2e-3 + 2e-2 * std::abs(numeric)) << "layer " << l << " w " << i;
    }
    for (Eigen::Index i = 0; i < net.bias(l).size(); ++i) {
      Mlp plus = net, minus = net;
      plus.bias(l)[i] += h;
      minus.bias(l)[i] -= h;
      double numeric = 0;
      if (!numeric_or_skip(plus, minus, x, x, &numeric)) continue;
      EXPECT_NEAR(grads.bias[l][i], numeric, 2e-3 + 2e-2 * std::abs(numeric)) << "layer " << l << " b " << i;
    }
  }
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    Matrix xp = x, xm = x;
    xp.data()[i] += h;
    xm.data()[i] -= h;
    double numeric = 0;
    if (!numeric_or_skip(net, net, xp, xm, &numeric)) continue;
    EXPECT_NEAR(input_grad.data()[i], numeric, 2e-3 + 2e-2 * std::abs(numeric)) << "input " << i;
  }
  EXPECT_GT(checked, 10 * skipped);  // nearly every derivative was checked
}

}  // namespace

// Small layers, all of whose passes are fused with their products (nn/fused_passes), and a
// middle layer wide enough for nn/gemm's products and the separate ReLU gradient.
const std::vector<int> kNarrowLayers = {4, 6, 5, 3}, kWideLayers = {4, 24, 20, 1};

TEST(Mlp, LinearOutputGradientsMatchFiniteDifferences) {
  check_gradients(kNarrowLayers, OutputActivation::kLinear);
  check_gradients(kWideLayers, OutputActivation::kLinear);
}
TEST(Mlp, TanhOutputGradientsMatchFiniteDifferences) {
  check_gradients(kNarrowLayers, OutputActivation::kTanh);
  check_gradients(kWideLayers, OutputActivation::kTanh);
}

TEST(Mlp, ForwardComputesReluLayersAndScaledTanh) {
  Mlp net({2, 2, 1}, OutputActivation::kTanh, 3.0f);
  net.weight(0) << 1.0f, -1.0f, 2.0f, 0.5f;
  net.bias(0) << 0.0f, -10.0f;  // second hidden unit is always off
  net.weight(1) << 0.5f, 7.0f;
  net.bias(1) << 0.1f;
  Vector x(2);
  x << 0.3f, -0.2f;
  const float hidden = 0.3f + 0.2f;
  EXPECT_NEAR(net.forward(x)[0], 3.0f * std::tanh(0.5f * hidden + 0.1f), 1e-6);
  Matrix batch(2, 1);
  batch << 0.3f, -0.2f;
  EXPECT_EQ(net.forward(batch)(0, 0), net.forward(x)[0]);
}

TEST(Mlp, ParametersRoundTripAndShapesAreChecked) {
  Rng rng(1);
  Mlp a({3, 8, 2}, OutputActivation::kLinear);
  a.init_uniform(rng);
  const std::vector<float> flat = a.parameters();
  EXPECT_EQ(flat.size(), a.parameter_count());
  EXPECT_EQ(flat.size(), 3u * 8 + 8 + 8 * 2 + 2);
  Mlp b({3, 8, 2}, OutputActivation::kLinear);
  b.set_parameters(flat.data(), flat.size());
  EXPECT_EQ(b.parameters(), flat);
  EXPECT_THROW(b.set_parameters(flat.data(), flat.size() - 1), InvalidInput);
  std::vector<float> bad = flat;
  bad[4] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(b.set_parameters(bad.data(), bad.size()), InvalidInput);
  EXPECT_EQ(b.parameters(), flat);  // a rejected load changes nothing
}

TEST(Mlp, InitialisationIsPyTorchUniform) {
  Rng rng(2);
  Mlp net({400, 300, 1}, OutputActivation::kLinear);
  net.init_uniform(rng);
  const float bound = 1.0f / 20.0f;
  EXPECT_LE(net.weight(0).maxCoeff(), bound);
  EXPECT_GE(net.weight(0).minCoeff(), -bound);
  EXPECT_GT(net.weight(0).maxCoeff(), 0.99f * bound);
}

TEST(Mlp, MacsAreSumOfInTimesOut) {
  Mlp actor({3, 400, 300, 1}, OutputActivation::kTanh, 2.0f);
  EXPECT_EQ(actor.macs_per_sample(), 3u * 400 + 400 * 300 + 300);
}

TEST(Mlp, SoftUpdateMixesParameters) {
  Mlp target({1, 1}, OutputActivation::kLinear), source({1, 1}, OutputActivation::kLinear);
  target.weight(0)(0, 0) = 1.0f;
  source.weight(0)(0, 0) = 3.0f;
  target.soft_update_from(source, 0.25f);
  EXPECT_FLOAT_EQ(target.weight(0)(0, 0), 0.25f * 3.0f + 0.75f * 1.0f);
}

}  // namespace tla
