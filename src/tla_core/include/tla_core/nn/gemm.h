// The networks' matrix products, c = op(a) · op(b), in one place: every forward and backward
// pass of Mlp goes through here, so the training step's speed is this function's speed.
#pragma once

#include "tla_core/common/types.h"

namespace tla {

enum class Transpose { kNo, kYes };

// c <- op(a) · op(b), c resized to the product's shape. Computed by oneDNN's sgemm on the
// calling thread only (the training step runs its updates on threads of its own).
// Throws InvalidInput if the inner dimensions differ or c is a or b.
void gemm(const Matrix& a, Transpose op_a, const Matrix& b, Transpose op_b, Matrix& c);

}  // namespace tla
