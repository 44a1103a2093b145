#include "tla_core/nn/adam.h"

#include <cmath>

#include "tla_core/common/archive.h"

namespace tla {
namespace {

// One fused pass per tensor (PyTorch's Adam, element by element): reading param, grad and both
// moments once each matters here, as the step is memory-bound. kCorrect2 = false leaves out the
// division by bias_correction2_sqrt, for when it is 1 and the division changes nothing.
template <bool kCorrect2>
void adam_update(float* __restrict param, const float* __restrict grad, float* __restrict m,
                 float* __restrict v, Eigen::Index size, const AdamConfig& c, float step_size,
                 float bias_correction2_sqrt) {
  const float keep1 = 1.0f - c.beta1, keep2 = 1.0f - c.beta2;
  for (Eigen::Index i = 0; i < size; ++i) {
    const float g = grad[i];
    m[i] = c.beta1 * m[i] + keep1 * g;
    v[i] = c.beta2 * v[i] + keep2 * (g * g);
    const float root = std::sqrt(v[i]);
    param[i] -= step_size * m[i] / ((kCorrect2 ? root / bias_correction2_sqrt : root) + c.epsilon);
  }
}

void adam_update(float* param, const float* grad, float* m, float* v, Eigen::Index size, const AdamConfig& c,
                 float step_size, float bias_correction2_sqrt) {
  // Two divisions and a square root per parameter bound this loop, on the divider. Once
  // sqrt(1 - beta2^t) rounds to 1 in float (beta2 = 0.999: from about step 16,600 on) the
  // first division is exact, and leaving it out saves a third of that work.
  if (bias_correction2_sqrt == 1.0f) {
    adam_update<false>(param, grad, m, v, size, c, step_size, bias_correction2_sqrt);
  } else {
    adam_update<true>(param, grad, m, v, size, c, step_size, bias_correction2_sqrt);
  }
}

}  // namespace

Adam::Adam(const Mlp& network, AdamConfig config)
    : config_(config),
      first_moment_(network.zero_gradients()),
      second_moment_(network.zero_gradients()) {}

namespace {

void save_moments(const MlpGradients& moments, ArchiveWriter& out) {
  out.u64(moments.weight.size());
  for (std::size_t l = 0; l < moments.weight.size(); ++l) {
    out.matrix(moments.weight[l]);
    out.vector(moments.bias[l]);
  }
}

void restore_moments(MlpGradients& moments, ArchiveReader& in, const std::string& what) {
  if (in.u64() != moments.weight.size()) in.fail(what + ": a different number of layers");
  for (std::size_t l = 0; l < moments.weight.size(); ++l) {
    Matrix weight = in.matrix();
    Vector bias = in.vector();
    if (weight.rows() != moments.weight[l].rows() || weight.cols() != moments.weight[l].cols() ||
        bias.size() != moments.bias[l].size()) {
      in.fail(what + ": layer " + std::to_string(l) + " has another shape");
    }
    moments.weight[l] = std::move(weight);
    moments.bias[l] = std::move(bias);
  }
}

}  // namespace

void Adam::save(ArchiveWriter& out) const {
  out.i64(steps_);
  save_moments(first_moment_, out);
  save_moments(second_moment_, out);
}

void Adam::restore(ArchiveReader& in, const std::string& what) {
  const std::int64_t steps = in.i64();
  if (steps < 0) in.fail(what + ": a negative step count");
  restore_moments(first_moment_, in, what + " first moment");
  restore_moments(second_moment_, in, what + " second moment");
  steps_ = static_cast<long>(steps);
}

void Adam::step(Mlp& network, const MlpGradients& grads) {
  ++steps_;
  const double bias_correction1 = 1.0 - std::pow(static_cast<double>(config_.beta1), steps_);
  const double bias_correction2 = 1.0 - std::pow(static_cast<double>(config_.beta2), steps_);
  const auto step_size = static_cast<float>(config_.learning_rate / bias_correction1);
  const auto bc2_sqrt = static_cast<float>(std::sqrt(bias_correction2));
  for (int l = 0; l < network.layer_count(); ++l) {
    // Written at once: taking these references marks the network's packed copy out of date.
    Matrix& weight = network.weight(l);
    Vector& bias = network.bias(l);
    adam_update(weight.data(), grads.weight[l].data(), first_moment_.weight[l].data(),
                second_moment_.weight[l].data(), weight.size(), config_, step_size, bc2_sqrt);
    adam_update(bias.data(), grads.bias[l].data(), first_moment_.bias[l].data(), second_moment_.bias[l].data(),
                bias.size(), config_, step_size, bc2_sqrt);
  }
}

}  // namespace tla
