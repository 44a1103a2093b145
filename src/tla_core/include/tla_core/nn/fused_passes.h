// The element-wise passes of a training forward and backward, fused with the thin products
// beside them: a layer of few inputs with its bias and ReLU, the ReLU's gradient with the next
// layer's bias gradient, and the input gradient of a layer of few outputs with that ReLU's
// gradient. Each pass over a batch costs a read and a write of it, so one pass instead of two
// or three is what these save (docs/benchmarks.md).
//
// The products sum their inner dimension as one in-order FMA chain. oneDNN's kernels sum a
// layer's forward product that way on every machine measured, and with AVX-512 the input
// gradient too, so there a network computes the bits it computed with separate passes; on AVX2
// (AMD Zen 2) oneDNN sums the input gradient in another order, so the bits differ from separate
// passes there, deterministically. The bias gradients add the batch's columns in order, as Mlp
// did.
#pragma once

#include "tla_core/common/types.h"

namespace tla {

// Inner dimensions up to this many go through these passes; wider products go to nn/gemm.
constexpr Eigen::Index kFusedInnerMax = 24;

// output = max(weight · input + bias, 0), weight out x in with in <= kFusedInnerMax; a NaN
// passes through the max, as Eigen's cwiseMax(0) lets it.
void relu_layer_few_inputs(const Matrix& weight, const Vector& bias, const Matrix& input, Matrix& output);

// grad = grad where activation > 0, else 0; then, if bias_grad is given, bias_grad = the sum of
// grad's columns.
void relu_gradient(const Matrix& activation, Matrix& grad, Vector* bias_grad);

// input_grad = weightᵀ · output_grad with weight out x in, out <= kFusedInnerMax, then
// relu_gradient(activation, input_grad, bias_grad) in the same pass.
void relu_input_gradient_few_outputs(const Matrix& weight, const Matrix& output_grad, const Matrix& activation,
                                     Matrix& input_grad, Vector* bias_grad);

}  // namespace tla
