// An Mlp's weights laid out for acting on one state at a time. Each weight column is padded to
// whole 64-byte blocks, so a layer is a sum of columns scaled by its inputs, and the columns
// whose input is zero (after a ReLU, about half) are skipped: the Hopper actor's 480 KB of
// weights stream from L2 for every state, and this halves what is read.
#pragma once

#include <vector>

#include "tla_core/common/types.h"
#include "tla_core/nn/mlp.h"

namespace tla {

class PackedMlp {
 public:
  explicit PackedMlp(const Mlp& network);
  // The network's output for one state; equal to Mlp's batch forward up to float rounding
  // (the sums run in another order), NaN and infinities included. Throws InvalidInput on a
  // wrong input size.
  Vector forward(const Vector& input) const;

  struct alignas(64) Block {
    float lanes[16];
  };

 private:
  struct Layer {
    int rows = 0;
    int cols = 0;
    int blocks = 0;              // per column: rows rounded up to whole blocks
    std::vector<Block> weights;  // column after column, each zero-padded to `blocks` blocks
    std::vector<Block> bias;
    bool skip_zero_inputs = true;  // false if a weight is not finite
  };
  std::vector<Layer> layers_;
  OutputActivation output_;
  float output_scale_;
  int widest_ = 0;       // most blocks of any layer's input or output
  int most_inputs_ = 0;  // most inputs of any layer
};

}  // namespace tla
