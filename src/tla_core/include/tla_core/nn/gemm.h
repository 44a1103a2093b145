// The networks' matrix products, c = op(a) · op(b), in one place: every forward and backward
// pass of Mlp goes through here, so the training step's speed is this function's speed.
#pragma once

#include "tla_core/common/types.h"

namespace tla {

enum class Transpose { kNo, kYes };

// The libraries a product can run on. Each is deterministic on one thread, but they round
// differently, so a product's library must depend on nothing but its shape.
enum class GemmLibrary { kOneDnnSgemm, kOneDnnMatmul, kOpenBlas };

// c <- op(a) · op(b), c resized to the product's shape, on the calling thread only (the
// training step runs its updates on threads of its own), by the library gemm_library picks.
// Throws InvalidInput if the inner dimensions differ or c is a or b.
void gemm(const Matrix& a, Transpose op_a, const Matrix& b, Transpose op_b, Matrix& c);

// The same on a given library (tests and benchmarks compare them).
void gemm(const Matrix& a, Transpose op_a, const Matrix& b, Transpose op_b, Matrix& c, GemmLibrary library);

// The fastest library for this product's shape, as measured by learner_benchmark's
// gemm_by_library on the machines in docs/benchmarks.md.
GemmLibrary gemm_library(const Matrix& a, Transpose op_a, const Matrix& b, Transpose op_b);

}  // namespace tla
