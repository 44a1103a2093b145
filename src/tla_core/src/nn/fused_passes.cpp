#include "tla_core/nn/fused_passes.h"

#include <algorithm>
#include <cmath>
#include <string>

#if defined(__AVX512F__) || defined(__AVX2__)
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
// The vector operations the passes need, on the widest registers the build targets. A load or
// store of the first count < kWidth lanes touches only those (the tail of a layer); the others
// read as 0.
struct Lanes {
  using Vec = __m512;
  static constexpr Eigen::Index kWidth = 16;
  // Four blocks of sums in flight cover the FMA latency with 32 registers to spare.
  static constexpr Eigen::Index kBlocks = 4;
  static __mmask16 first(Eigen::Index count) { return static_cast<__mmask16>((1u << count) - 1u); }
  static Vec load(const float* p) { return _mm512_loadu_ps(p); }
  static Vec load_first(const float* p, Eigen::Index count) { return _mm512_maskz_loadu_ps(first(count), p); }
  static void store(float* p, Vec v) { _mm512_storeu_ps(p, v); }
  static void store_first(float* p, Vec v, Eigen::Index count) { _mm512_mask_storeu_ps(p, first(count), v); }
  static Vec broadcast(float x) { return _mm512_set1_ps(x); }
  static Vec mul(Vec a, Vec b) { return _mm512_mul_ps(a, b); }
  static Vec fmadd(Vec a, Vec b, Vec c) { return _mm512_fmadd_ps(a, b, c); }
  static Vec add(Vec a, Vec b) { return _mm512_add_ps(a, b); }
  // max(0, v) is 0 > v ? 0 : v, std::max(v, 0)'s order, as Eigen's cwiseMax: a NaN stays NaN.
  static Vec relu(Vec v) { return _mm512_max_ps(_mm512_setzero_ps(), v); }
  // g where the activation is positive, else 0.
  static Vec where_positive(Vec activation, Vec g) {
    return _mm512_maskz_mov_ps(_mm512_cmp_ps_mask(activation, _mm512_setzero_ps(), _CMP_GT_OQ), g);
  }
};
#define TLA_FUSED_PASSES_VECTORISED
#elif defined(__AVX2__) && defined(__FMA__)
struct Lanes {
  using Vec = __m256;
  static constexpr Eigen::Index kWidth = 8;
  // With 16 registers, eight blocks of sums: enough chains to cover an FMA latency of 5 cycles
  // on two units.
  static constexpr Eigen::Index kBlocks = 8;
  static __m256i first(Eigen::Index count) {
    return _mm256_cmpgt_epi32(_mm256_set1_epi32(static_cast<int>(count)), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
  }
  static Vec load(const float* p) { return _mm256_loadu_ps(p); }
  static Vec load_first(const float* p, Eigen::Index count) { return _mm256_maskload_ps(p, first(count)); }
  static void store(float* p, Vec v) { _mm256_storeu_ps(p, v); }
  static void store_first(float* p, Vec v, Eigen::Index count) { _mm256_maskstore_ps(p, first(count), v); }
  static Vec broadcast(float x) { return _mm256_set1_ps(x); }
  static Vec mul(Vec a, Vec b) { return _mm256_mul_ps(a, b); }
  static Vec fmadd(Vec a, Vec b, Vec c) { return _mm256_fmadd_ps(a, b, c); }
  static Vec add(Vec a, Vec b) { return _mm256_add_ps(a, b); }
  static Vec relu(Vec v) { return _mm256_max_ps(_mm256_setzero_ps(), v); }
  static Vec where_positive(Vec activation, Vec g) {
    return _mm256_and_ps(_mm256_cmp_ps(activation, _mm256_setzero_ps(), _CMP_GT_OQ), g);
  }
};
#define TLA_FUSED_PASSES_VECTORISED
#endif

#if defined(TLA_FUSED_PASSES_VECTORISED)
using Vec = Lanes::Vec;

// Whole registers but at a layer's tail: a masked store is microcoded on AMD's cores (dozens of
// cycles), so only the tail takes it.
Vec load(const float* p, Eigen::Index count) {
  return count == Lanes::kWidth ? Lanes::load(p) : Lanes::load_first(p, count);
}
void store(float* p, Vec v, Eigen::Index count) {
  if (count == Lanes::kWidth) return Lanes::store(p, v);
  Lanes::store_first(p, v, count);
}

// For each block of count <= Lanes::kWidth outputs from i: finish(i, count, sum) with
// sum = Σ_k weights[k * n + i..] · x[k], one FMA chain in order of k. Lanes::kBlocks blocks at a
// time keep their sums in registers over the whole chain, so each output is written once.
template <class Finish>
void chain(const float* weights, const float* x, Eigen::Index inner, Eigen::Index n, Finish finish) {
  constexpr Eigen::Index kWidth = Lanes::kWidth, kBlocks = Lanes::kBlocks;
  Eigen::Index i = 0;
  for (; i + kWidth * kBlocks <= n; i += kWidth * kBlocks) {
    Vec sum[kBlocks];
    const Vec x0 = Lanes::broadcast(x[0]);
    for (Eigen::Index b = 0; b < kBlocks; ++b) sum[b] = Lanes::mul(Lanes::load(weights + i + b * kWidth), x0);
    for (Eigen::Index k = 1; k < inner; ++k) {
      const float* w = weights + k * n + i;
      const Vec xk = Lanes::broadcast(x[k]);
      for (Eigen::Index b = 0; b < kBlocks; ++b) sum[b] = Lanes::fmadd(Lanes::load(w + b * kWidth), xk, sum[b]);
    }
    for (Eigen::Index b = 0; b < kBlocks; ++b) finish(i + b * kWidth, kWidth, sum[b]);
  }
  for (; i < n; i += kWidth) {
    const Eigen::Index count = std::min(n - i, kWidth);
    Vec sum = Lanes::mul(load(weights + i, count), Lanes::broadcast(x[0]));
    for (Eigen::Index k = 1; k < inner; ++k) {
      sum = Lanes::fmadd(load(weights + k * n + i, count), Lanes::broadcast(x[k]), sum);
    }
    finish(i, count, sum);
  }
}

void relu_layer_columns(const float* weights, const float* bias, const float* input, Eigen::Index in,
                        Eigen::Index out, Eigen::Index batch, float* output) {
  for (Eigen::Index s = 0; s < batch; ++s) {
    float* z = output + s * out;
    chain(weights, input + s * in, in, out, [z, bias](Eigen::Index i, Eigen::Index count, Vec sum) {
      store(z + i, Lanes::relu(Lanes::add(sum, load(bias + i, count))), count);
    });
  }
}

void relu_input_gradient_columns(const float* transposed, const float* output_grad, const float* activation,
                                 Eigen::Index out, Eigen::Index in, Eigen::Index batch, float* input_grad,
                                 float* bias) {
  for (Eigen::Index s = 0; s < batch; ++s) {
    float* column = input_grad + s * in;
    const float* a = activation + s * in;
    chain(transposed, output_grad + s * out, out, in, [column, a, bias](Eigen::Index i, Eigen::Index count, Vec sum) {
      const Vec g = Lanes::where_positive(load(a + i, count), sum);
      store(column + i, g, count);
      if (bias != nullptr) store(bias + i, Lanes::add(load(bias + i, count), g), count);
    });
  }
}
#else
// The same sums one output at a time, for machines without AVX2.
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
