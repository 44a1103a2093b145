#include "tla_core/nn/packed_mlp.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "tla_core/common/error.h"
#include "tla_core/common/finite.h"

namespace tla {
namespace {

// One register of floats: 16 with AVX-512, else 8. A generic vector wider than the target's
// registers GCC splits with stores and reloads through the stack, which slows every layer.
#if defined(__AVX512F__)
constexpr unsigned kLaneWidth = 16;
#else
constexpr unsigned kLaneWidth = 8;
#endif
typedef float Lanes __attribute__((vector_size(kLaneWidth * sizeof(float)), may_alias));
// Lanes per 64-byte block of the packed layout.
constexpr unsigned kLanesPerBlock = sizeof(PackedMlp::Block) / sizeof(Lanes);
static_assert(kLanesPerBlock * sizeof(Lanes) == sizeof(PackedMlp::Block), "a block is whole registers");

float lane(const Lanes* values, unsigned i) { return values[i / kLaneWidth][i % kLaneWidth]; }

// One nonzero input of a layer: its weight column and its value.
struct Term {
  const Lanes* column;
  float scale;
};

// y = bias + sum over j of x[j] * column j, skipping the zero inputs unless the layer has a
// non-finite weight (0 * inf is NaN, as in the batch pass). The nonzero inputs are gathered
// first: a branch per column would mispredict on about half of them. Padding lanes stay zero
// (zero weights and bias), so ReLU and the next layer may run over whole blocks. A column is
// `vectors` registers long.
void layer_forward(const Lanes* __restrict weights, const Lanes* __restrict bias, unsigned vectors, unsigned cols,
                   bool skip_zero_inputs, const Lanes* __restrict x, bool relu, Term* __restrict terms,
                   Lanes* __restrict out) {
  unsigned count = 0;
  for (unsigned j = 0; j < cols; ++j) {
    const float scale = lane(x, j);
    terms[count] = {weights + static_cast<std::size_t>(j) * vectors, scale};
    count += scale != 0.0f || !skip_zero_inputs;
  }
  for (unsigned i = 0; i < vectors; ++i) out[i] = bias[i];
  // Four columns per pass over the output: a quarter of the output loads and stores, and the
  // same sums in the same order as one column at a time.
  unsigned k = 0;
  for (; k + 4 <= count; k += 4) {
    const Term t0 = terms[k], t1 = terms[k + 1], t2 = terms[k + 2], t3 = terms[k + 3];
    for (unsigned i = 0; i < vectors; ++i) {
      Lanes sum = out[i];
      sum += t0.column[i] * t0.scale;
      sum += t1.column[i] * t1.scale;
      sum += t2.column[i] * t2.scale;
      sum += t3.column[i] * t3.scale;
      out[i] = sum;
    }
  }
  for (; k < count; ++k) {
    const Term t = terms[k];
    for (unsigned i = 0; i < vectors; ++i) out[i] += t.column[i] * t.scale;
  }
  if (relu) {
    // NaN stays NaN, as in the batch pass's max(x, 0).
    const Lanes zero = {};
    for (unsigned i = 0; i < vectors; ++i) out[i] = out[i] < zero ? zero : out[i];
  }
}

}  // namespace

PackedMlp::PackedMlp(const Mlp& network)
    : output_(network.output_activation()), output_scale_(network.output_scale()) {
  for (int l = 0; l < network.layer_count(); ++l) {
    const Matrix& w = network.weight(l);
    Layer layer;
    layer.rows = static_cast<int>(w.rows());
    layer.cols = static_cast<int>(w.cols());
    layer.blocks = (layer.rows + 15) / 16;
    // Zeroed, padding included; a weight column is contiguous here and in w: one copy each.
    layer.weights.assign(static_cast<std::size_t>(layer.blocks) * layer.cols, Block{});
    layer.bias.assign(layer.blocks, Block{});
    float* const columns = reinterpret_cast<float*>(layer.weights.data());
    for (int j = 0; j < layer.cols; ++j) {
      std::copy_n(w.col(j).data(), layer.rows, columns + static_cast<std::size_t>(j) * layer.blocks * 16);
    }
    std::copy_n(network.bias(l).data(), layer.rows, reinterpret_cast<float*>(layer.bias.data()));
    layer.skip_zero_inputs = all_finite(w.data(), static_cast<std::size_t>(w.size()));
    widest_ = std::max({widest_, layer.blocks, (layer.cols + 15) / 16});
    most_inputs_ = std::max(most_inputs_, layer.cols);
    layers_.push_back(std::move(layer));
  }
}

Vector PackedMlp::forward(const Vector& input) const {
  if (layers_.empty()) {  // a network without layers (default-constructed) passes its input on
    return output_ == OutputActivation::kTanh ? Vector(output_scale_ * input.array().tanh()) : input;
  }
  const int in = layers_.front().cols;
  if (input.size() != in) {
    throw InvalidInput("network input: expected " + std::to_string(in) + " values, got " +
                       std::to_string(input.size()));
  }
  // One allocation per pass: two layer buffers taking turns (a layer reads the previous one's
  // output) and the nonzero inputs' terms.
  std::vector<Block> buffers(2 * static_cast<std::size_t>(widest_));
  std::vector<Term> terms(most_inputs_);
  Lanes* x = reinterpret_cast<Lanes*>(buffers.data());
  Lanes* y = x + static_cast<std::size_t>(widest_) * kLanesPerBlock;
  for (int i = 0; i < in; ++i) x[i / kLaneWidth][i % kLaneWidth] = input[i];
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    const Layer& layer = layers_[l];
    layer_forward(reinterpret_cast<const Lanes*>(layer.weights.data()), reinterpret_cast<const Lanes*>(layer.bias.data()),
                  layer.blocks * kLanesPerBlock, layer.cols, layer.skip_zero_inputs, x, l + 1 < layers_.size(), terms.data(), y);
    std::swap(x, y);
  }
  const int out = layers_.back().rows;
  Vector result(out);
  for (int i = 0; i < out; ++i) {
    const float z = lane(x, i);
    result[i] = output_ == OutputActivation::kTanh ? output_scale_ * std::tanh(z) : z;
  }
  return result;
}

}  // namespace tla
