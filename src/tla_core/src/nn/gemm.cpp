#include "tla_core/nn/gemm.h"

#include <cblas.h>
#include <omp.h>

#include <oneapi/dnnl/dnnl.hpp>

#include <map>
#include <string>
#include <tuple>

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

// A product in the libraries' row-major terms: c[m x n] = op(a)[m x k] · op(b)[k x n]. Our
// column-major c = op(a) · op(b) is the row-major cᵀ = op(b)ᵀ · op(a)ᵀ on the same buffers.
struct RowMajorProduct {
  bool transpose_a, transpose_b;
  dnnl::memory::dim m, n, k;
  const float* a;
  const float* b;
  float* c;
  dnnl::memory::dim lda() const { return transpose_a ? m : k; }
  dnnl::memory::dim ldb() const { return transpose_b ? k : n; }
};

#if defined(__AVX512F__)
// An output of this few rows (columns in the row-major terms) is an output layer's forward
// product or weight gradient, or a small input's gradient: with AVX-512, OpenBLAS runs most of
// those faster than oneDNN, and the rest about as fast (docs/benchmarks.md, products by library).
constexpr dnnl::memory::dim kNarrow = 8;
#endif

GemmLibrary library_for([[maybe_unused]] const RowMajorProduct& p) {
#if defined(__AVX512F__)
  if (p.n <= kNarrow) return GemmLibrary::kOpenBlas;
  // The input gradient, dX = dY · W: oneDNN's matmul (its brgemm kernels) runs it faster than
  // its own sgemm. On the forward and weight-gradient products sgemm is the faster.
  if (!p.transpose_a && p.transpose_b) return GemmLibrary::kOneDnnMatmul;
  return GemmLibrary::kOneDnnSgemm;
#else
  // Without AVX-512, oneDNN's sgemm is the fastest or close to it on every product but a
  // 2-output layer's weight gradient, and far faster than OpenBLAS on narrow ones; its matmul
  // runs on the same kernels, the same bits. So it takes them all (docs/benchmarks.md).
  return GemmLibrary::kOneDnnSgemm;
#endif
}

// oneDNN matmul primitives, one per shape and per thread, made on first use: a network's
// passes repeat a few dozen shapes.
class MatmulCache {
 public:
  void run(const RowMajorProduct& p) {
    const Key key{p.transpose_a, p.transpose_b, p.m, p.n, p.k};
    auto it = entries_.find(key);
    if (it == entries_.end()) it = entries_.emplace(key, make(p)).first;
    Entry& e = it->second;
    e.a.set_data_handle(const_cast<float*>(p.a));
    e.b.set_data_handle(const_cast<float*>(p.b));
    e.c.set_data_handle(p.c);
    e.matmul.execute(stream_, {{DNNL_ARG_SRC, e.a}, {DNNL_ARG_WEIGHTS, e.b}, {DNNL_ARG_DST, e.c}});
  }

 private:
  using Key = std::tuple<bool, bool, dnnl::memory::dim, dnnl::memory::dim, dnnl::memory::dim>;
  struct Entry {
    dnnl::matmul matmul;
    dnnl::memory a, b, c;
  };

  Entry make(const RowMajorProduct& p) const {
    using dnnl::memory;
    const memory::desc a({p.m, p.k}, memory::data_type::f32,
                         p.transpose_a ? memory::dims{1, p.m} : memory::dims{p.k, 1});
    const memory::desc b({p.k, p.n}, memory::data_type::f32,
                         p.transpose_b ? memory::dims{1, p.k} : memory::dims{p.n, 1});
    const memory::desc c({p.m, p.n}, memory::data_type::f32, memory::dims{p.n, 1});
    const dnnl::matmul::primitive_desc description(dnnl::matmul::desc(a, b, c), engine_);
    return {dnnl::matmul(description), memory(a, engine_, DNNL_MEMORY_NONE), memory(b, engine_, DNNL_MEMORY_NONE),
            memory(c, engine_, DNNL_MEMORY_NONE)};
  }

  dnnl::engine engine_{dnnl::engine::kind::cpu, 0};
  dnnl::stream stream_{engine_};
  std::map<Key, Entry> entries_;
};

void run(const RowMajorProduct& p, GemmLibrary library) {
  switch (library) {
    case GemmLibrary::kOpenBlas:
      cblas_sgemm(CblasRowMajor, p.transpose_a ? CblasTrans : CblasNoTrans, p.transpose_b ? CblasTrans : CblasNoTrans,
                  static_cast<int>(p.m), static_cast<int>(p.n), static_cast<int>(p.k), 1.0f, p.a,
                  static_cast<int>(p.lda()), p.b, static_cast<int>(p.ldb()), 0.0f, p.c, static_cast<int>(p.n));
      return;
    case GemmLibrary::kOneDnnMatmul: {
      thread_local MatmulCache cache;
      cache.run(p);
      return;
    }
    case GemmLibrary::kOneDnnSgemm: {
      const dnnl_status_t status = dnnl_sgemm(p.transpose_a ? 'T' : 'N', p.transpose_b ? 'T' : 'N', p.m, p.n, p.k, 1.0f,
                                              p.a, p.lda(), p.b, p.ldb(), 0.0f, p.c, p.n);
      if (status != dnnl_success) {
        throw InvalidInput("gemm: oneDNN sgemm failed with status " + std::to_string(static_cast<int>(status)));
      }
      return;
    }
  }
}

// The same buffers in the libraries' terms; c is the output's data (null for the choice alone).
RowMajorProduct describe(const Matrix& a, Transpose op_a, const Matrix& b, Transpose op_b, float* c) {
  return {op_b == Transpose::kYes, op_a == Transpose::kYes, cols(b, op_b), rows(a, op_a), cols(a, op_a),
          b.data(), a.data(), c};
}

// Checks the operands and sizes c for the product.
RowMajorProduct prepare(const Matrix& a, Transpose op_a, const Matrix& b, Transpose op_b, Matrix& c) {
  // c is resized and written while a and b are read.
  if (&c == &a || &c == &b) throw InvalidInput("gemm: expected an output that is neither input");
  const Eigen::Index k = cols(a, op_a);
  if (rows(b, op_b) != k) {
    throw InvalidInput("gemm: expected op(b) with " + std::to_string(k) + " rows, got " +
                       std::to_string(rows(b, op_b)));
  }
  c.resize(rows(a, op_a), cols(b, op_b));
  return describe(a, op_a, b, op_b, c.data());
}

void multiply(const RowMajorProduct& p, Matrix& c, GemmLibrary library) {
  if (c.size() == 0) return;
  if (p.k == 0) {
    c.setZero();
    return;
  }
  use_one_openmp_thread();
  try {
    run(p, library);
  } catch (const dnnl::error& e) {
    throw InvalidInput("gemm: oneDNN failed (" + std::string(e.what()) + ") on a " + std::to_string(p.n) + "x" +
                       std::to_string(p.k) + " by " + std::to_string(p.k) + "x" + std::to_string(p.m) + " product");
  }
}

}  // namespace

void gemm(const Matrix& a, Transpose op_a, const Matrix& b, Transpose op_b, Matrix& c) {
  const RowMajorProduct p = prepare(a, op_a, b, op_b, c);
  multiply(p, c, library_for(p));
}

void gemm(const Matrix& a, Transpose op_a, const Matrix& b, Transpose op_b, Matrix& c, GemmLibrary library) {
  multiply(prepare(a, op_a, b, op_b, c), c, library);
}

GemmLibrary gemm_library(const Matrix& a, Transpose op_a, const Matrix& b, Transpose op_b) {
  return library_for(describe(a, op_a, b, op_b, nullptr));
}

}  // namespace tla
