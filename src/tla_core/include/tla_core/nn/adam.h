// Adam (Kingma & Ba) with PyTorch's update order and bias correction.
#pragma once

#include <string>
#include <vector>

#include "tla_core/nn/mlp.h"

namespace tla {

struct AdamConfig {
  float learning_rate = 3e-4f;
  float beta1 = 0.9f;
  float beta2 = 0.999f;
  float epsilon = 1e-8f;
};

class Adam {
 public:
  Adam() = default;
  Adam(const Mlp& network, AdamConfig config);
  void step(Mlp& network, const MlpGradients& grads);
  long steps() const { return steps_; }
  // A checkpoint's copy: the step count and both moments (restore checks their shapes).
  void save(ArchiveWriter& out) const;
  void restore(ArchiveReader& in, const std::string& what);

 private:
  AdamConfig config_;
  long steps_ = 0;
  MlpGradients first_moment_;
  MlpGradients second_moment_;
};

}  // namespace tla
