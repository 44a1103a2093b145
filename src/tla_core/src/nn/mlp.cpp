#include "tla_core/nn/mlp.h"

#include <cmath>

#include "tla_core/common/archive.h"
#include "tla_core/common/error.h"
#include "tla_core/common/finite.h"
#include "tla_core/nn/fused_passes.h"
#include "tla_core/nn/gemm.h"
#include "tla_core/nn/packed_mlp.h"

namespace tla {

std::string to_string(OutputActivation activation) {
  return activation == OutputActivation::kTanh ? "tanh" : "linear";
}

OutputActivation output_activation_from_string(const std::string& name) {
  if (name == "tanh") return OutputActivation::kTanh;
  if (name == "linear") return OutputActivation::kLinear;
  throw InvalidInput("output: expected 'tanh' or 'linear', got '" + name + "'");
}

Mlp::Mlp(std::vector<int> layer_sizes, OutputActivation output, float output_scale)
    : layer_sizes_(std::move(layer_sizes)), output_(output), output_scale_(output_scale) {
  if (layer_sizes_.size() < 2) throw InvalidInput("layer_sizes: expected at least 2 sizes");
  for (const int size : layer_sizes_) {
    if (size < 1) throw InvalidInput("layer_sizes: expected sizes >= 1, got " + std::to_string(size));
  }
  for (std::size_t i = 0; i + 1 < layer_sizes_.size(); ++i) {
    weights_.push_back(Matrix::Zero(layer_sizes_[i + 1], layer_sizes_[i]));
    biases_.push_back(Vector::Zero(layer_sizes_[i + 1]));
  }
}

void Mlp::init_uniform(Rng& rng) {
  ++revision_;
  for (int l = 0; l < layer_count(); ++l) {
    const double bound = 1.0 / std::sqrt(static_cast<double>(weights_[l].cols()));
    for (Eigen::Index i = 0; i < weights_[l].size(); ++i) {
      weights_[l].data()[i] = static_cast<float>(rng.uniform(-bound, bound));
    }
    for (Eigen::Index i = 0; i < biases_[l].size(); ++i) {
      biases_[l][i] = static_cast<float>(rng.uniform(-bound, bound));
    }
  }
}

Matrix Mlp::forward(const Matrix& input) const {
  Trace trace;
  return forward(input, trace);
}

Vector Mlp::forward(const Vector& input) const { return packed_.get(*this, revision_)->forward(input); }

Mlp::PackedCache& Mlp::PackedCache::operator=(const PackedCache&) {
  const std::lock_guard<std::mutex> lock(mutex_);
  packed_.reset();
  return *this;
}

std::shared_ptr<const PackedMlp> Mlp::PackedCache::get(const Mlp& network, std::uint64_t revision) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!packed_ || revision_ != revision) {
    packed_ = std::make_shared<const PackedMlp>(network);
    revision_ = revision;
  }
  return packed_;
}

const Matrix& Mlp::forward(const Matrix& input, Trace& trace) const {
  trace.inputs.resize(weights_.size());
  trace.inputs[0] = input;
  for (int l = 0; l < layer_count(); ++l) {
    const bool hidden = l + 1 < layer_count();
    Matrix& z = hidden ? trace.inputs[l + 1] : trace.output;
    if (hidden && weights_[l].cols() <= kFusedInnerMax) {
      relu_layer_few_inputs(weights_[l], biases_[l], trace.inputs[l], z);
      continue;
    }
    gemm(weights_[l], Transpose::kNo, trace.inputs[l], Transpose::kNo, z);
    // Bias and ReLU in one pass over the product.
    if (hidden) {
      z = (z.colwise() + biases_[l]).cwiseMax(0.0f);
    } else {
      z.colwise() += biases_[l];
    }
  }
  if (output_ == OutputActivation::kTanh) trace.output = output_scale_ * trace.output.array().tanh();
  return trace.output;
}

void Mlp::backward(const Trace& trace, const Matrix& output_grad, MlpGradients* grads,
                   Matrix* input_grad) const {
  Matrix delta;
  if (output_ == OutputActivation::kTanh) {
    // y = s*tanh(z): dy/dz = s * (1 - (y/s)^2)
    const float inv = 1.0f / output_scale_;
    delta = output_grad.array() * (output_scale_ * (1.0f - (trace.output.array() * inv).square()));
  } else {
    delta = output_grad;
  }
  Matrix previous;
  const int top = layer_count() - 1;
  if (grads != nullptr) {
    // Column by column: contiguous reads (a row-wise sum strides across the batch). The hidden
    // layers' bias gradients come out of the ReLU passes below.
    Vector& bias_grad = grads->bias[top];
    bias_grad.setZero(delta.rows());
    for (Eigen::Index b = 0; b < delta.cols(); ++b) bias_grad += delta.col(b);
  }
  for (int l = top; l >= 0; --l) {
    if (grads != nullptr) gemm(delta, Transpose::kNo, trace.inputs[l], Transpose::kYes, grads->weight[l]);
    if (l == 0) {
      if (input_grad != nullptr) gemm(weights_[l], Transpose::kYes, delta, Transpose::kNo, previous);
      break;
    }
    // ReLU: the gradient passes where the activation was positive.
    Vector* const below_bias_grad = grads != nullptr ? &grads->bias[l - 1] : nullptr;
    if (weights_[l].rows() <= kFusedInnerMax) {
      relu_input_gradient_few_outputs(weights_[l], delta, trace.inputs[l], previous, below_bias_grad);
    } else {
      gemm(weights_[l], Transpose::kYes, delta, Transpose::kNo, previous);
      relu_gradient(trace.inputs[l], previous, below_bias_grad);
    }
    std::swap(delta, previous);
  }
  if (input_grad != nullptr) *input_grad = std::move(previous);
}

void Mlp::soft_update_from(const Mlp& source, float tau) {
  ++revision_;
  const float keep = 1.0f - tau;
  for (int l = 0; l < layer_count(); ++l) {
    weights_[l] = tau * source.weights_[l] + keep * weights_[l];
    biases_[l] = tau * source.biases_[l] + keep * biases_[l];
  }
}

std::size_t Mlp::parameter_count() const {
  std::size_t count = 0;
  for (int l = 0; l < layer_count(); ++l) count += weights_[l].size() + biases_[l].size();
  return count;
}

void Mlp::save(ArchiveWriter& out) const {
  out.u64(layer_sizes_.size());
  for (const int size : layer_sizes_) out.u64(static_cast<std::uint64_t>(size));
  out.floats(parameters());
}

void Mlp::restore(ArchiveReader& in, const std::string& what) {
  const std::uint64_t layers = in.u64();
  std::vector<int> sizes;
  for (std::uint64_t i = 0; i < layers && i <= layer_sizes_.size(); ++i) sizes.push_back(static_cast<int>(in.u64()));
  if (sizes != layer_sizes_) in.fail(what + ": layer sizes differ from this run's network");
  const std::vector<float> values = in.floats();
  try {
    set_parameters(values.data(), values.size());
  } catch (const InvalidInput& e) {
    in.fail(what + ": " + e.what());
  }
}

std::vector<float> Mlp::parameters() const {
  std::vector<float> flat;
  flat.reserve(parameter_count());
  for (int l = 0; l < layer_count(); ++l) {
    flat.insert(flat.end(), weights_[l].data(), weights_[l].data() + weights_[l].size());
    flat.insert(flat.end(), biases_[l].data(), biases_[l].data() + biases_[l].size());
  }
  return flat;
}

void Mlp::check_parameters(const float* data, std::size_t size) const {
  if (size != parameter_count()) {
    throw InvalidInput("parameters: expected " + std::to_string(parameter_count()) +
                       " floats, got " + std::to_string(size));
  }
  if (!all_finite(data, size)) {
    throw InvalidInput("parameters[" + std::to_string(first_non_finite(data, size)) +
                       "]: expected a finite number");
  }
}

void Mlp::set_parameters(const float* data, std::size_t size) {
  check_parameters(data, size);
  ++revision_;
  for (int l = 0; l < layer_count(); ++l) {
    std::copy(data, data + weights_[l].size(), weights_[l].data());
    data += weights_[l].size();
    std::copy(data, data + biases_[l].size(), biases_[l].data());
    data += biases_[l].size();
  }
}

std::uint64_t Mlp::macs_per_sample() const {
  std::uint64_t macs = 0;
  for (int l = 0; l < layer_count(); ++l) macs += static_cast<std::uint64_t>(weights_[l].size());
  return macs;
}

MlpGradients Mlp::zero_gradients() const {
  MlpGradients grads;
  for (int l = 0; l < layer_count(); ++l) {
    grads.weight.push_back(Matrix::Zero(weights_[l].rows(), weights_[l].cols()));
    grads.bias.push_back(Vector::Zero(biases_[l].size()));
  }
  return grads;
}

std::string layer_sizes_text(const std::vector<int>& sizes) {
  std::string text;
  for (const int s : sizes) text += (text.empty() ? "" : "x") + std::to_string(s);
  return text;
}

void copy_parameters(const Mlp& source, Mlp& target, const char* agent) {
  if (source.layer_sizes() != target.layer_sizes()) {
    throw InvalidInput(std::string(agent) + " weights: expected layer sizes " + layer_sizes_text(target.layer_sizes()));
  }
  const std::vector<float> values = source.parameters();
  target.set_parameters(values.data(), values.size());
}

}  // namespace tla
