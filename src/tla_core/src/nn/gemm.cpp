#include "tla_core/nn/gemm.h"

#include <omp.h>

#include <oneapi/dnnl/dnnl.h>

#include <string>

#include "tla_core/common/error.h"

namespace tla {
namespace {

// oneDNN parallelises one product over the OpenMP threads of its caller; ours stay on one
// core each. The thread count is a per-thread setting, hence once per calling thread.
void use_one_openmp_thread() {
  thread_local const bool configured = [] {
    omp_set_num_threads(1);
    return true;
  }();
  static_cast<void>(configured);
}

Eigen::Index rows(const Matrix& m, Transpose op) { return op == Transpose::kNo ? m.rows() : m.cols(); }
Eigen::Index cols(const Matrix& m, Transpose op) { return op == Transpose::kNo ? m.cols() : m.rows(); }

}  // namespace

void gemm(const Matrix& a, Transpose op_a, const Matrix& b, Transpose op_b, Matrix& c) {
  // c is resized and written while a and b are read.
  if (&c == &a || &c == &b) throw InvalidInput("gemm: expected an output that is neither input");
  const Eigen::Index m = rows(a, op_a), k = cols(a, op_a), n = cols(b, op_b);
  if (rows(b, op_b) != k) {
    throw InvalidInput("gemm: expected op(b) with " + std::to_string(k) + " rows, got " +
                       std::to_string(rows(b, op_b)));
  }
  c.resize(m, n);
  if (c.size() == 0) return;
  if (k == 0) {
    c.setZero();
    return;
  }
  use_one_openmp_thread();
  // oneDNN's sgemm is row-major: a column-major m x n product is the row-major n x m product
  // op(b)ᵀ · op(a)ᵀ, whose operands are the same buffers read row-major.
  const char trans_a = op_a == Transpose::kNo ? 'N' : 'T';
  const char trans_b = op_b == Transpose::kNo ? 'N' : 'T';
  const dnnl_status_t status =
      dnnl_sgemm(trans_b, trans_a, n, m, k, 1.0f, b.data(), b.rows(), a.data(), a.rows(), 0.0f, c.data(), c.rows());
  if (status != dnnl_success) {
    throw InvalidInput("gemm: oneDNN sgemm failed with status " + std::to_string(static_cast<int>(status)) +
                       " on a " + std::to_string(m) + "x" + std::to_string(k) + " by " + std::to_string(k) + "x" +
                       std::to_string(n) + " product");
  }
}

}  // namespace tla
