// A float32 multi-layer perceptron: linear layers with ReLU between them and a linear or
// scaled-tanh output; forward, backprop, and (de)serialisation to one flat float vector.
// Batches are matrices with one sample per column, so every layer is one GEMM (nn/gemm); a
// single state runs on a packed copy of the weights (nn/packed_mlp), cached here.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "tla_core/common/rng.h"
#include "tla_core/common/types.h"

namespace tla {

class ArchiveReader;
class ArchiveWriter;

enum class OutputActivation { kLinear, kTanh };

std::string to_string(OutputActivation activation);
OutputActivation output_activation_from_string(const std::string& name);

class PackedMlp;

struct MlpGradients {
  std::vector<Matrix> weight;
  std::vector<Vector> bias;
};

class Mlp {
 public:
  // What backward needs from a training forward pass; reuse one per call site to avoid
  // reallocating the activations every update.
  struct Trace {
    std::vector<Matrix> inputs;  // inputs[i] = input of layer i
    Matrix output;
  };

  Mlp() = default;
  // layer_sizes = {in, hidden..., out}. Weights start at zero; call init_uniform.
  Mlp(std::vector<int> layer_sizes, OutputActivation output, float output_scale = 1.0f);

  // PyTorch's default Linear initialisation: weights and biases U(-1/sqrt(in), 1/sqrt(in)).
  void init_uniform(Rng& rng);

  Matrix forward(const Matrix& input) const;
  // One state (acting): runs on the packed copy, rebuilt after the weights change. Safe to call
  // from several threads at once while none changes the weights. Throws InvalidInput on a wrong
  // input size.
  Vector forward(const Vector& input) const;
  const Matrix& forward(const Matrix& input, Trace& trace) const;
  // Given dL/d(output) of the traced pass, sets grads (if given) and dL/d(input) (if given).
  void backward(const Trace& trace, const Matrix& output_grad, MlpGradients* grads,
                Matrix* input_grad) const;

  // target <- tau * source + (1 - tau) * target, parameter by parameter.
  void soft_update_from(const Mlp& source, float tau);

  std::vector<float> parameters() const;
  // Throws InvalidInput if the size does not match parameter_count() or a value is not finite.
  void set_parameters(const float* data, std::size_t size);
  // set_parameters' checks alone.
  void check_parameters(const float* data, std::size_t size) const;
  // A checkpoint's copy: the layer sizes and every parameter. restore throws InvalidInput
  // (naming `what`) unless the stored sizes are this network's.
  void save(ArchiveWriter& out) const;
  void restore(ArchiveReader& in, const std::string& what);
  std::size_t parameter_count() const;

  const std::vector<int>& layer_sizes() const { return layer_sizes_; }
  OutputActivation output_activation() const { return output_; }
  float output_scale() const { return output_scale_; }
  int input_size() const { return layer_sizes_.front(); }
  int output_size() const { return layer_sizes_.back(); }
  int layer_count() const { return static_cast<int>(weights_.size()); }
  // Multiply-accumulates of one forward pass for one sample (biases ignored).
  std::uint64_t macs_per_sample() const;

  const Matrix& weight(int layer) const { return weights_[layer]; }
  const Vector& bias(int layer) const { return biases_[layer]; }
  // For writing (the optimiser). Each call marks the packed copy out of date, so write through
  // the reference before the next single-state pass; never hold it across one.
  Matrix& weight(int layer) {
    ++revision_;
    return weights_[layer];
  }
  Vector& bias(int layer) {
    ++revision_;
    return biases_[layer];
  }
  MlpGradients zero_gradients() const;

 private:
  std::vector<int> layer_sizes_;
  OutputActivation output_ = OutputActivation::kLinear;
  float output_scale_ = 1.0f;
  std::vector<Matrix> weights_;  // out x in
  std::vector<Vector> biases_;

  // The packed copy of some revision of the weights; a copied or assigned-to network starts
  // without one (its revision number may equal the one the old copy was packed at).
  class PackedCache {
   public:
    PackedCache() = default;
    PackedCache(const PackedCache&) {}
    PackedCache& operator=(const PackedCache&);
    std::shared_ptr<const PackedMlp> get(const Mlp& network, std::uint64_t revision) const;

   private:
    mutable std::mutex mutex_;
    mutable std::shared_ptr<const PackedMlp> packed_;
    mutable std::uint64_t revision_ = 0;
  };
  std::uint64_t revision_ = 0;  // bumped by every change of the weights
  PackedCache packed_;
};

// "400x300x1": layer sizes as the error messages name them.
std::string layer_sizes_text(const std::vector<int>& sizes);
// Copies source's parameters into target; throws InvalidInput (naming `agent`) unless the layer
// sizes match.
void copy_parameters(const Mlp& source, Mlp& target, const char* agent);

}  // namespace tla
