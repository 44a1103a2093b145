#include "tla_core/nn/fused_passes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "tla_core/common/error.h"
#include "tla_core/common/rng.h"
#include "tla_core/nn/gemm.h"

namespace tla {
namespace {

Matrix random_matrix(Eigen::Index rows, Eigen::Index cols, Rng& rng) {
  Matrix m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.uniform(-2.0, 2.0));
  return m;
}

// Σ_k a(r, k) · b(k, c) as one FMA chain in order of k, the sum the passes promise.
float chain(const Matrix& a, const Matrix& b, Eigen::Index r, Eigen::Index c) {
  float sum = a(r, 0) * b(0, c);
  for (Eigen::Index k = 1; k < a.cols(); ++k) sum = std::fma(a(r, k), b(k, c), sum);
  return sum;
}

// Bit for bit, and without comparing NaN to itself false.
void expect_same_bits(const Matrix& expected, const Matrix& actual) {
  ASSERT_EQ(expected.rows(), actual.rows());
  ASSERT_EQ(expected.cols(), actual.cols());
  for (Eigen::Index i = 0; i < expected.size(); ++i) {
    ASSERT_EQ(std::memcmp(&expected.data()[i], &actual.data()[i], sizeof(float)), 0)
        << "element " << i << ": " << expected.data()[i] << " against " << actual.data()[i];
  }
}

// Outputs (or inputs, for the gradient) of a layer: two of the passes' blocks of 64 sums and a
// tail of 13, so both the blocked loop and the masked one run, on AVX-512 and on AVX2.
constexpr Eigen::Index kLayerWidth = 141;

TEST(FusedPasses, ReluLayerIsTheInOrderChainPlusBiasThenRelu) {
  Rng rng(1);
  for (const Eigen::Index in : {Eigen::Index{1}, Eigen::Index{4}, kFusedInnerMax}) {
    const Matrix weight = random_matrix(kLayerWidth, in, rng), input = random_matrix(in, 9, rng);
    const Vector bias = random_matrix(kLayerWidth, 1, rng);
    Matrix expected(kLayerWidth, 9);
    for (Eigen::Index c = 0; c < 9; ++c) {
      for (Eigen::Index r = 0; r < kLayerWidth; ++r) expected(r, c) = std::max(chain(weight, input, r, c) + bias[r], 0.0f);
    }
    Matrix output;
    relu_layer_few_inputs(weight, bias, input, output);
    expect_same_bits(expected, output);
    EXPECT_GT((output.array() > 0.0f).count(), kLayerWidth * 9 / 4);  // both sides of the ReLU were taken
    EXPECT_LT((output.array() > 0.0f).count(), kLayerWidth * 9 * 3 / 4);
    // The same numbers as the library product (which may round in another order elsewhere).
    Matrix product;
    gemm(weight, Transpose::kNo, input, Transpose::kNo, product);
    const Matrix reference = (product.colwise() + bias).cwiseMax(0.0f);
    EXPECT_LT((reference - output).cwiseAbs().maxCoeff(), 1e-5f);
  }
}

TEST(FusedPasses, ReluLayerPassesNaNAsEigensMaxDoes) {
  Matrix weight(2, 1);
  weight << 1.0f, -1.0f;
  Vector bias = Vector::Zero(2);
  Matrix input(1, 2);
  input << std::numeric_limits<float>::quiet_NaN(), 3.0f;
  Matrix output;
  relu_layer_few_inputs(weight, bias, input, output);
  EXPECT_TRUE(std::isnan(output(0, 0)) && std::isnan(output(1, 0)));
  EXPECT_EQ(output(0, 1), 3.0f);
  EXPECT_EQ(output(1, 1), 0.0f);
  const Matrix product = (weight * input).colwise() + bias;
  EXPECT_TRUE(std::isnan(product.cwiseMax(0.0f)(0, 0)));  // what the separate pass did
}

TEST(FusedPasses, ReluGradientMasksAndSumsTheColumnsInOrder) {
  Rng rng(2);
  const Matrix activation = random_matrix(300, 11, rng).cwiseMax(0.0f), grad = random_matrix(300, 11, rng);
  const Matrix masked = (activation.array() > 0.0f).select(grad.array(), 0.0f).matrix();
  Vector expected_bias = Vector::Zero(300);
  for (Eigen::Index c = 0; c < 11; ++c) expected_bias += masked.col(c);

  Matrix with_bias = grad, without_bias = grad;
  Vector bias_grad = Vector::Constant(300, 7.0f);  // overwritten, not added to
  relu_gradient(activation, with_bias, &bias_grad);
  relu_gradient(activation, without_bias, nullptr);
  expect_same_bits(masked, with_bias);
  expect_same_bits(masked, without_bias);
  expect_same_bits(expected_bias, bias_grad);
}

TEST(FusedPasses, InputGradientOfFewOutputsIsTheChainMaskedWithItsBiasGradient) {
  Rng rng(3);
  for (const Eigen::Index out : {Eigen::Index{1}, Eigen::Index{3}, kFusedInnerMax}) {
    const Matrix weight = random_matrix(out, kLayerWidth, rng), output_grad = random_matrix(out, 6, rng);
    const Matrix activation = random_matrix(kLayerWidth, 6, rng).cwiseMax(0.0f);
    const Matrix transposed = weight.transpose();
    Matrix expected(kLayerWidth, 6);
    Vector expected_bias = Vector::Zero(kLayerWidth);
    for (Eigen::Index c = 0; c < 6; ++c) {
      for (Eigen::Index r = 0; r < kLayerWidth; ++r) {
        expected(r, c) = activation(r, c) > 0.0f ? chain(transposed, output_grad, r, c) : 0.0f;
      }
      expected_bias += expected.col(c);
    }
    Matrix input_grad;
    Vector bias_grad;
    relu_input_gradient_few_outputs(weight, output_grad, activation, input_grad, &bias_grad);
    expect_same_bits(expected, input_grad);
    expect_same_bits(expected_bias, bias_grad);
    Matrix product;
    gemm(weight, Transpose::kYes, output_grad, Transpose::kNo, product);
    relu_gradient(activation, product, nullptr);
    EXPECT_LT((product - input_grad).cwiseAbs().maxCoeff(), 1e-5f);
  }
}

TEST(FusedPasses, RejectShapesTheyDoNotTake) {
  Rng rng(4);
  Matrix output;
  Vector bias_grad;
  const Matrix wide = random_matrix(5, kFusedInnerMax + 1, rng);
  EXPECT_THROW(relu_layer_few_inputs(wide, Vector::Zero(5), random_matrix(kFusedInnerMax + 1, 2, rng), output),
               InvalidInput);
  EXPECT_THROW(relu_layer_few_inputs(random_matrix(5, 3, rng), Vector::Zero(4), random_matrix(3, 2, rng), output),
               InvalidInput);
  EXPECT_THROW(relu_layer_few_inputs(random_matrix(5, 3, rng), Vector::Zero(5), random_matrix(2, 2, rng), output),
               InvalidInput);
  Matrix grad = random_matrix(5, 2, rng);
  EXPECT_THROW(relu_gradient(random_matrix(5, 3, rng), grad, &bias_grad), InvalidInput);
  EXPECT_THROW(relu_input_gradient_few_outputs(random_matrix(kFusedInnerMax + 1, 5, rng),
                                               random_matrix(kFusedInnerMax + 1, 2, rng), random_matrix(5, 2, rng),
                                               output, &bias_grad),
               InvalidInput);
  EXPECT_THROW(relu_input_gradient_few_outputs(random_matrix(2, 5, rng), random_matrix(2, 2, rng),
                                               random_matrix(4, 2, rng), output, &bias_grad),
               InvalidInput);
}

}  // namespace
}  // namespace tla
