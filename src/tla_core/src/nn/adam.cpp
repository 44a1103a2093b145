#include "tla_core/nn/adam.h"

#include <cmath>

namespace tla {
namespace {

template <typename Param, typename Moment>
void adam_update(Param& param, const Moment& grad, Moment& m, Moment& v, const AdamConfig& c,
                 float step_size, float bias_correction2_sqrt) {
  m = c.beta1 * m + (1.0f - c.beta1) * grad;
  v = c.beta2 * v + (1.0f - c.beta2) * grad.cwiseProduct(grad);
  param.array() -= step_size * m.array() / (v.array().sqrt() / bias_correction2_sqrt + c.epsilon);
}

}  // namespace

Adam::Adam(const Mlp& network, AdamConfig config)
    : config_(config),
      first_moment_(network.zero_gradients()),
      second_moment_(network.zero_gradients()) {}

void Adam::step(Mlp& network, const MlpGradients& grads) {
  ++steps_;
  const double bias_correction1 = 1.0 - std::pow(static_cast<double>(config_.beta1), steps_);
  const double bias_correction2 = 1.0 - std::pow(static_cast<double>(config_.beta2), steps_);
  const auto step_size = static_cast<float>(config_.learning_rate / bias_correction1);
  const auto bc2_sqrt = static_cast<float>(std::sqrt(bias_correction2));
  for (int l = 0; l < network.layer_count(); ++l) {
    adam_update(network.weight(l), grads.weight[l], first_moment_.weight[l],
                second_moment_.weight[l], config_, step_size, bc2_sqrt);
    adam_update(network.bias(l), grads.bias[l], first_moment_.bias[l], second_moment_.bias[l],
                config_, step_size, bc2_sqrt);
  }
}

}  // namespace tla
