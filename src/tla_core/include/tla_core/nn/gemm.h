// The networks' matrix products, c = op(a) · op(b), in one place: every forward and backward
// pass of Mlp goes through here, so the training step's speed is this function's speed.
#pragma once

#include "tla_core/common/types.h"

namespace tla {

enum class Transpose { kNo, kYes };

// The libraries a product can run on. Each is deterministic on one thread, but they round
// differently, so a product's library must depend on nothing but its shape.
enum class GemmLibrary { kOneDnnSgemm, kOneDnnMatmul, kOpenBlas };

// c <- op(a) · op(b), c resized to the product's shape, by the library gemm_library picks, on
// the calling thread only (the training step runs its updates on threads of its own). oneDNN's
// products are held to one thread here; OpenBLAS's follow the process's setting, which
// configure_process() (common/process.h) makes one thread.
// Throws InvalidInput if the inner dimensions differ, c is a or b, or oneDNN fails.
void gemm(const Matrix& a, Transpose op_a, const Matrix& b, Transpose op_b, Matrix& c);

// The same on a given library (tests and benchmarks compare them).
void gemm(const Matrix& a, Transpose op_a, const Matrix& b, Transpose op_b, Matrix& c, GemmLibrary library);

// The library for this product's shape: the fastest, or within about 15 % of it on a product of
// a few µs, in learner_benchmark's table of each product on each library (docs/benchmarks.md).
GemmLibrary gemm_library(const Matrix& a, Transpose op_a, const Matrix& b, Transpose op_b);

}  // namespace tla
