#include "tla_core/nn/fused_passes.h"

#include <cmath>
#include <string>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

#include "tla_core/common/error.h"

// Built with -ffp-contract=off: a product and an add written apart must stay apart, or the bias
// would join the chain's last FMA and round differently.
namespace tla {
namespace {

// Called on every training pass: the message is built only on failure.
template <class Message>
void require(bool condition, Message what) {
  if (!condition) throw InvalidInput(what());
}

// The ReLU's gradient: it passes where the activation was positive.
inline float relu_grad(float activation, float grad) { return activation > 0.0f ? grad : 0.0f; }

#if defined(__AVX512F__)
// For each block of 16 (or fewer, masked) outputs from i: finish(i, mask, sum) with
// sum = Σ_k weights[k * n + i..] · x[k], one FMA chain in order of k. Four blocks at a time keep
// their sums in registers over the whole chain, so each output is written once.
template <class Finish>
void chain(const float* weights, const float* x, Eigen::Index inner, Eigen::Index n, Finish finish) {
  constexpr Eigen::Index kWidth = 16, kBlocks = 4;
  Eigen::Index i = 0;
  for (; i + kWidth * kBlocks <= n; i += kWidth * kBlocks) {
    __m512 sum[kBlocks];
    const __m512 x0 = _mm512_set1_ps(x[0]);
    for (Eigen::Index b = 0; b < kBlocks; ++b) sum[b] = _mm512_mul_ps(_mm512_loadu_ps(weights + i + b * kWidth), x0);
    for (Eigen::Index k = 1; k < inner; ++k) {
      const float* w = weights + k * n + i;
      const __m512 xk = _mm512_set1_ps(x[k]);
      for (Eigen::Index b = 0; b < kBlocks; ++b) sum[b] = _mm512_fmadd_ps(_mm512_loadu_ps(w + b * kWidth), xk, sum[b]);
    }
    for (Eigen::Index b = 0; b < kBlocks; ++b) finish(i + b * kWidth, static_cast<__mmask16>(0xFFFF), sum[b]);
  }
  for (; i < n; i += kWidth) {
    const Eigen::Index left = n - i;
    const auto mask = static_cast<__mmask16>(left >= kWidth ? 0xFFFF : (1u << left) - 1u);
    __m512 sum = _mm512_mul_ps(_mm512_maskz_loadu_ps(mask, weights + i), _mm512_set1_ps(x[0]));
    for (Eigen::Index k = 1; k < inner; ++k) {
      sum = _mm512_fmadd_ps(_mm512_maskz_loadu_ps(mask, weights + k * n + i), _mm512_set1_ps(x[k]), sum);
    }
    finish(i, mask, sum);
  }
}

void relu_layer_columns(const float* weights, const float* bias, const float* input, Eigen::Index in,
                        Eigen::Index out, Eigen::Index batch, float* output) {
  const __m512 zero = _mm512_setzero_ps();
  for (Eigen::Index s = 0; s < batch; ++s) {
    float* z = output + s * out;
    chain(weights, input + s * in, in, out, [z, bias, zero](Eigen::Index i, __mmask16 mask, __m512 sum) {
      // max(0, v) is 0 > v ? 0 : v, std::max(v, 0)'s order, as Eigen's cwiseMax: a NaN stays NaN.
      const __m512 v = _mm512_add_ps(sum, _mm512_maskz_loadu_ps(mask, bias + i));
      _mm512_mask_storeu_ps(z + i, mask, _mm512_max_ps(zero, v));
    });
  }
}

void relu_input_gradient_columns(const float* transposed, const float* output_grad, const float* activation,
                                 Eigen::Index out, Eigen::Index in, Eigen::Index batch, float* input_grad,
                                 float* bias) {
  const __m512 zero = _mm512_setzero_ps();
  for (Eigen::Index s = 0; s < batch; ++s) {
    float* column = input_grad + s * in;
    const float* a = activation + s * in;
    chain(transposed, output_grad + s * out, out, in,
          [column, a, bias, zero](Eigen::Index i, __mmask16 mask, __m512 sum) {
            const __mmask16 active = _mm512_mask_cmp_ps_mask(mask, _mm512_maskz_loadu_ps(mask, a + i), zero, _CMP_GT_OQ);
            const __m512 g = _mm512_maskz_mov_ps(active, sum);
            _mm512_mask_storeu_ps(column + i, mask, g);
            if (bias != nullptr) {
              _mm512_mask_storeu_ps(bias + i, mask, _mm512_add_ps(_mm512_maskz_loadu_ps(mask, bias + i), g));
            }
          });
  }
}
#else
// The same sums one output at a time, for machines without AVX-512.
float chain_at(const float* weights, const float* x, Eigen::Index inner, Eigen::Index n, Eigen::Index i) {
  float sum = weights[i] * x[0];
  for (Eigen::Index k = 1; k < inner; ++k) sum = std::fma(weights[k * n + i], x[k], sum);
  return sum;
}

void relu_layer_columns(const float* weights, const float* bias, const float* input, Eigen::Index in,
                        Eigen::Index out, Eigen::Index batch, float* output) {
  for (Eigen::Index s = 0; s < batch; ++s) {
    for (Eigen::Index i = 0; i < out; ++i) {
      const float v = chain_at(weights, input + s * in, in, out, i) + bias[i];
      output[s * out + i] = v < 0.0f ? 0.0f : v;  // std::max(v, 0)'s order: a NaN stays NaN
    }
  }
}

void relu_input_gradient_columns(const float* transposed, const float* output_grad, const float* activation,
                                 Eigen::Index out, Eigen::Index in, Eigen::Index batch, float* input_grad,
                                 float* bias) {
  for (Eigen::Index s = 0; s < batch; ++s) {
    for (Eigen::Index i = 0; i < in; ++i) {
      const float g = relu_grad(activation[s * in + i], chain_at(transposed, output_grad + s * out, out, in, i));
      input_grad[s * in + i] = g;
      if (bias != nullptr) bias[i] += g;
    }
  }
}
#endif

}  // namespace

void relu_layer_few_inputs(const Matrix& weight, const Vector& bias, const Matrix& input, Matrix& output) {
  const Eigen::Index in = weight.cols(), out = weight.rows(), batch = input.cols();
  require(in >= 1 && in <= kFusedInnerMax, [&] {
    return "relu_layer_few_inputs: expected 1 to " + std::to_string(kFusedInnerMax) + " inputs, got " +
           std::to_string(in);
  });
  require(input.rows() == in && bias.size() == out, [&] {
    return "relu_layer_few_inputs: expected an input of " + std::to_string(in) + " rows and a bias of " +
           std::to_string(out);
  });
  require(&output != &input, [&] { return "relu_layer_few_inputs: expected an output that is not the input"; });
  output.resize(out, batch);
  relu_layer_columns(weight.data(), bias.data(), input.data(), in, out, batch, output.data());
}

void relu_gradient(const Matrix& activation, Matrix& grad, Vector* bias_grad) {
  require(activation.rows() == grad.rows() && activation.cols() == grad.cols(),
          [&] { return "relu_gradient: expected a gradient of the activation's shape"; });
  float* bias = nullptr;
  if (bias_grad != nullptr) {
    bias_grad->setZero(grad.rows());
    bias = bias_grad->data();
  }
  const Eigen::Index n = grad.rows();
  for (Eigen::Index s = 0; s < grad.cols(); ++s) {
    const float* __restrict a = activation.col(s).data();
    float* __restrict g = grad.col(s).data();
    if (bias == nullptr) {
      for (Eigen::Index i = 0; i < n; ++i) g[i] = relu_grad(a[i], g[i]);
      continue;
    }
    for (Eigen::Index i = 0; i < n; ++i) {
      g[i] = relu_grad(a[i], g[i]);
      bias[i] += g[i];
    }
  }
}

void relu_input_gradient_few_outputs(const Matrix& weight, const Matrix& output_grad, const Matrix& activation,
                                     Matrix& input_grad, Vector* bias_grad) {
  const Eigen::Index out = weight.rows(), in = weight.cols(), batch = output_grad.cols();
  require(out >= 1 && out <= kFusedInnerMax, [&] {
    return "relu_input_gradient_few_outputs: expected 1 to " + std::to_string(kFusedInnerMax) + " outputs, got " +
           std::to_string(out);
  });
  require(output_grad.rows() == out && activation.rows() == in && activation.cols() == batch, [&] {
    return "relu_input_gradient_few_outputs: expected an output gradient of " + std::to_string(out) +
           " rows and an activation of " + std::to_string(in) + " rows by the batch";
  });
  require(&input_grad != &output_grad && &input_grad != &activation,
          [&] { return "relu_input_gradient_few_outputs: expected an input gradient that is neither input"; });
  // Columns of weightᵀ, so the chain reads each contiguously.
  const Matrix transposed = weight.transpose();
  input_grad.resize(in, batch);
  float* bias = nullptr;
  if (bias_grad != nullptr) {
    bias_grad->setZero(in);
    bias = bias_grad->data();
  }
  relu_input_gradient_columns(transposed.data(), output_grad.data(), activation.data(), out, in, batch,
                              input_grad.data(), bias);
}

}  // namespace tla
