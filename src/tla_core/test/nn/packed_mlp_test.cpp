#include "tla_core/nn/packed_mlp.h"

#include <gtest/gtest.h>

#include <limits>
#include <thread>

#include "tla_core/common/error.h"

namespace tla {
namespace {

Mlp random_network(std::vector<int> sizes, OutputActivation output, unsigned seed) {
  Mlp net(std::move(sizes), output, 2.0f);
  Rng rng(seed);
  net.init_uniform(rng);
  return net;
}

// The batch forward (GEMM) on a one-column batch, as the reference.
Vector batch_forward(const Mlp& net, const Vector& state) { return net.forward(Matrix(state)).col(0); }

TEST(PackedMlp, MatchesTheBatchForwardForOddAndWideLayers) {
  // 5 and 37 rows: a partial block, and a layer of several blocks ending in a partial one.
  for (const auto output : {OutputActivation::kLinear, OutputActivation::kTanh}) {
    const Mlp net = random_network({7, 37, 5, 3}, output, 1);
    const PackedMlp packed(net);
    for (int k = 0; k < 20; ++k) {
      const Vector state = Vector::Random(7) * 3.0f;
      EXPECT_LT((packed.forward(state) - batch_forward(net, state)).cwiseAbs().maxCoeff(), 1e-5f);
    }
  }
}

TEST(PackedMlp, MatchesTheBatchForwardForTheHopperActor) {
  const Mlp net = random_network({11, 400, 300, 3}, OutputActivation::kTanh, 2);
  const PackedMlp packed(net);
  for (int k = 0; k < 10; ++k) {
    const Vector state = Vector::Random(11);
    EXPECT_LT((packed.forward(state) - batch_forward(net, state)).cwiseAbs().maxCoeff(), 1e-5f);
  }
}

TEST(PackedMlp, ZeroInputsAndDeadUnitsGiveTheBiases) {
  Mlp net = random_network({4, 20, 2}, OutputActivation::kLinear, 3);
  const Vector zero = Vector::Zero(4);
  // A zero state: every product is skipped, the hidden layer is ReLU(bias).
  EXPECT_LT((PackedMlp(net).forward(zero) - batch_forward(net, zero)).cwiseAbs().maxCoeff(), 1e-6f);
  // All hidden units off: the output is the last bias exactly.
  net.bias(0).setConstant(-100.0f);
  const Vector out = PackedMlp(net).forward(Vector::Ones(4));
  EXPECT_EQ(out, net.bias(1));
}

// A diverged network must give non-finite actions (which the env rejects), as the batch pass does.
TEST(PackedMlp, NonFiniteWeightsAndInputsGiveNonFiniteOutputs) {
  Mlp net = random_network({3, 20, 2}, OutputActivation::kLinear, 10);
  const Vector state = Vector::Ones(3);
  Mlp nan_weight = net;
  nan_weight.weight(0)(4, 1) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(PackedMlp(nan_weight).forward(state).allFinite());
  EXPECT_FALSE(batch_forward(nan_weight, state).allFinite());
  // An infinite weight on an input that is zero: 0 * inf is NaN in both passes.
  Mlp inf_weight = net;
  inf_weight.weight(0)(0, 2) = std::numeric_limits<float>::infinity();
  Vector zero_last = state;
  zero_last[2] = 0.0f;
  EXPECT_FALSE(PackedMlp(inf_weight).forward(zero_last).allFinite());
  EXPECT_FALSE(batch_forward(inf_weight, zero_last).allFinite());
  // A NaN in the state.
  Vector nan_state = state;
  nan_state[0] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(PackedMlp(net).forward(nan_state).allFinite());
}

TEST(PackedMlp, ANetworkWithoutLayersPassesItsInputOn) {
  const Mlp empty;
  const Vector state = Vector::Random(3);
  EXPECT_EQ(PackedMlp(empty).forward(state), state);
  EXPECT_EQ(empty.forward(state), state);
}

TEST(PackedMlp, WrongInputSizeIsRejected) {
  const PackedMlp packed(random_network({3, 8, 1}, OutputActivation::kLinear, 4));
  try {
    packed.forward(Vector::Zero(4));
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("expected 3 values, got 4"), std::string::npos) << e.what();
  }
}

// Mlp::forward(Vector) runs on a cached packed copy: every change of the weights must reach it.
TEST(PackedMlp, MlpSingleStateForwardFollowsEveryChangeOfTheWeights) {
  Mlp net = random_network({3, 16, 2}, OutputActivation::kTanh, 5);
  const Vector state = Vector::Random(3);
  auto expect_current = [&](const char* after) {
    EXPECT_LT((net.forward(state) - batch_forward(net, state)).cwiseAbs().maxCoeff(), 1e-5f) << after;
  };
  expect_current("construction");
  Rng rng(9);
  net.init_uniform(rng);
  expect_current("init_uniform");
  std::vector<float> params = net.parameters();
  for (float& p : params) p *= -0.5f;
  net.set_parameters(params.data(), params.size());
  expect_current("set_parameters");
  const Mlp other = random_network({3, 16, 2}, OutputActivation::kTanh, 6);
  net.soft_update_from(other, 0.5f);
  expect_current("soft_update_from");
  net.weight(0)(0, 0) += 1.0f;
  net.bias(1)[1] -= 0.5f;
  expect_current("weight() and bias()");
  // Assignment from a network whose revision count may equal this one's.
  Mlp fresh = random_network({3, 16, 2}, OutputActivation::kTanh, 7);
  fresh.forward(state);
  net.forward(state);
  net = other;
  expect_current("assignment");
  Mlp copy(net);
  copy.weight(1).setZero();
  expect_current("a change to a copy");
  EXPECT_LT((copy.forward(state) - batch_forward(copy, state)).cwiseAbs().maxCoeff(), 1e-5f);
}

TEST(PackedMlp, ConcurrentSingleStateForwardsAgree) {
  const Mlp net = random_network({11, 400, 300, 3}, OutputActivation::kTanh, 8);
  const Vector state = Vector::Random(11);
  Vector results[4];
  std::vector<std::thread> threads;
  for (Vector& result : results) {
    threads.emplace_back([&] { result = net.forward(state); });
  }
  for (std::thread& t : threads) t.join();
  for (const Vector& result : results) EXPECT_EQ(result, results[0]);
}

}  // namespace
}  // namespace tla
