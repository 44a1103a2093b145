#include "tla_core/nn/gemm.h"

#include <gtest/gtest.h>

#include <iostream>
#include <thread>
#include <utility>

#include "tla_core/common/error.h"

namespace tla {
namespace {

// The product computed in double, as the reference.
Matrix reference(const Matrix& a, Transpose op_a, const Matrix& b, Transpose op_b) {
  Eigen::MatrixXd da = a.cast<double>(), db = b.cast<double>();
  if (op_a == Transpose::kYes) da.transposeInPlace();
  if (op_b == Transpose::kYes) db.transposeInPlace();
  return (da * db).cast<float>();
}

Matrix random(Eigen::Index rows, Eigen::Index cols, unsigned seed) {
  std::srand(seed);
  return Matrix::Random(rows, cols);
}

TEST(Gemm, AllFourTranspositionsMatchTheProduct) {
  // Odd sizes, so no dimension is a multiple of a kernel's block.
  const Eigen::Index m = 37, k = 53, n = 29;
  for (const Transpose op_a : {Transpose::kNo, Transpose::kYes}) {
    for (const Transpose op_b : {Transpose::kNo, Transpose::kYes}) {
      const Matrix a = op_a == Transpose::kNo ? random(m, k, 1) : random(k, m, 1);
      const Matrix b = op_b == Transpose::kNo ? random(k, n, 2) : random(n, k, 2);
      Matrix c(3, 3);  // the wrong shape: gemm resizes it
      gemm(a, op_a, b, op_b, c);
      ASSERT_EQ(c.rows(), m);
      ASSERT_EQ(c.cols(), n);
      EXPECT_LT((c - reference(a, op_a, b, op_b)).cwiseAbs().maxCoeff(), 1e-4f)
          << "op_a " << (op_a == Transpose::kYes) << " op_b " << (op_b == Transpose::kYes);
    }
  }
}

constexpr GemmLibrary kLibraries[] = {GemmLibrary::kOneDnnSgemm, GemmLibrary::kOneDnnMatmul, GemmLibrary::kOpenBlas};

// Wide and narrow (a dimension under the choice's threshold of 8), so every library runs on
// every layout, as the choice by shape may send it.
// Inner dimensions of 1 and 2 too: an output layer's input gradient.
TEST(Gemm, EveryLibraryMatchesTheProductInEveryTransposition) {
  for (const auto& [m, k] : {std::pair<Eigen::Index, Eigen::Index>{37, 53}, {3, 53}, {37, 1}, {37, 2}}) {
    const Eigen::Index n = 29;
    for (const GemmLibrary library : kLibraries) {
      for (const Transpose op_a : {Transpose::kNo, Transpose::kYes}) {
        for (const Transpose op_b : {Transpose::kNo, Transpose::kYes}) {
          const Matrix a = op_a == Transpose::kNo ? random(m, k, 1) : random(k, m, 1);
          const Matrix b = op_b == Transpose::kNo ? random(k, n, 2) : random(n, k, 2);
          Matrix c;
          gemm(a, op_a, b, op_b, c, library);
          ASSERT_EQ(c.rows(), m);
          ASSERT_EQ(c.cols(), n);
          EXPECT_LT((c - reference(a, op_a, b, op_b)).cwiseAbs().maxCoeff(), 1e-4f)
              << "library " << static_cast<int>(library) << " m " << m << " k " << k << " op_a " << (op_a == Transpose::kYes)
              << " op_b " << (op_b == Transpose::kYes);
        }
      }
    }
  }
}

// The choice measured in docs/benchmarks.md, for a 400-300 layer on a batch of 256. With
// AVX-512: OpenBLAS for an output layer's products and a small input's gradient, oneDNN's matmul
// for the input gradient, its sgemm for the rest. Without it, oneDNN's sgemm for all.
#if defined(__AVX512F__)
constexpr GemmLibrary kWide = GemmLibrary::kOneDnnSgemm, kInputGradient = GemmLibrary::kOneDnnMatmul,
                      kNarrowOutput = GemmLibrary::kOpenBlas;
#else
constexpr GemmLibrary kWide = GemmLibrary::kOneDnnSgemm, kInputGradient = GemmLibrary::kOneDnnSgemm,
                      kNarrowOutput = GemmLibrary::kOneDnnSgemm;
#endif

TEST(Gemm, LibraryIsChosenByShape) {
  const Matrix w = random(300, 400, 3), x = random(400, 256, 4), dy = random(300, 256, 5);
  EXPECT_EQ(gemm_library(w, Transpose::kNo, x, Transpose::kNo), kWide);             // forward
  EXPECT_EQ(gemm_library(dy, Transpose::kNo, x, Transpose::kYes), kWide);           // dW
  EXPECT_EQ(gemm_library(w, Transpose::kYes, dy, Transpose::kNo), kInputGradient);  // dX
  const Matrix out = random(2, 300, 6), dout = random(2, 256, 7), h = random(300, 256, 8);
  EXPECT_EQ(gemm_library(out, Transpose::kNo, h, Transpose::kNo), kNarrowOutput);    // forward
  EXPECT_EQ(gemm_library(dout, Transpose::kNo, h, Transpose::kYes), kNarrowOutput);  // dW
  const Matrix first = random(400, 4, 9), dfirst = random(400, 256, 10);
  EXPECT_EQ(gemm_library(first, Transpose::kYes, dfirst, Transpose::kNo), kNarrowOutput);  // dX
  // The threshold: an output of 8 rows (Ant's actor) is narrow, one of 9 is not.
  EXPECT_EQ(gemm_library(random(8, 300, 11), Transpose::kNo, h, Transpose::kNo), kNarrowOutput);
  EXPECT_EQ(gemm_library(random(9, 300, 12), Transpose::kNo, h, Transpose::kNo), kWide);
}

// gemm without a library runs the one gemm_library names: the same bits as asking for it. That
// shows only on operands on which some other library rounds differently, and which libraries do
// depends on the machine's kernels (without AVX-512 oneDNN's matmul runs on its sgemm kernels;
// with OPENBLAS_CORETYPE=Haswell on an AVX-512 machine, OpenBLAS and oneDNN agree on a narrow
// output layer's product up to inner dimensions of a few hundred). So each kind of product tries
// inner dimensions until one shows a difference, and is tested there; a kind on which every
// library gives the same bits is reported, since no choice between them can change a result.
TEST(Gemm, RunsOnTheLibraryItPicks) {
  struct Kind {
    const char* name;
    Eigen::Index rows, cols;  // of the product
    Transpose op_a;
    GemmLibrary expected;
  };
  const Kind kinds[] = {{"forward 300x400 by 400x256", 300, 256, Transpose::kNo, kWide},
                        {"input gradient 300x1000 by 1000x256", 300, 256, Transpose::kYes, kInputGradient},
                        {"output layer 2x300 by 300x256", 2, 256, Transpose::kNo, kNarrowOutput}};
  int tested = 0;
  for (const Kind& kind : kinds) {
    bool shown = false;
    unsigned seed = 13;
    for (const Eigen::Index inner : {Eigen::Index{400}, Eigen::Index{1000}, Eigen::Index{3001}, Eigen::Index{9973}}) {
      const Matrix a = kind.op_a == Transpose::kNo ? random(kind.rows, inner, seed) : random(inner, kind.rows, seed);
      const Matrix b = random(inner, kind.cols, seed + 1);
      seed += 2;
      if (gemm_library(a, kind.op_a, b, Transpose::kNo) != kind.expected) continue;  // another kind at this size
      Matrix picked, asked;
      gemm(a, kind.op_a, b, Transpose::kNo, picked);
      gemm(a, kind.op_a, b, Transpose::kNo, asked, kind.expected);
      EXPECT_EQ(picked, asked) << kind.name << ", inner dimension " << inner;
      for (const GemmLibrary other : kLibraries) {
        if (other == kind.expected) continue;
        Matrix elsewhere;
        gemm(a, kind.op_a, b, Transpose::kNo, elsewhere, other);
        shown = shown || elsewhere != asked;
      }
      if (shown) break;
    }
    if (shown) {
      ++tested;
    } else {
      std::cout << "[   NOTE   ] " << kind.name << ": every library gives the same bits on this machine, so the pick "
                << "cannot change a result\n";
    }
  }
  if (tested == 0) GTEST_SKIP() << "every library gives the same bits on every product tried";
}

// oneDNN's matmul keeps a primitive per shape and points it at each call's buffers: a second
// product of the same shape must read its own operands, not the first call's.
TEST(Gemm, MatmulOfARepeatedShapeReadsItsOwnOperands) {
  const Matrix w1 = random(300, 400, 11), w2 = random(300, 400, 12), dy1 = random(300, 256, 13),
               dy2 = random(300, 256, 14);
  Matrix first, second, again;
  gemm(w1, Transpose::kYes, dy1, Transpose::kNo, first, GemmLibrary::kOneDnnMatmul);
  gemm(w2, Transpose::kYes, dy2, Transpose::kNo, second, GemmLibrary::kOneDnnMatmul);
  EXPECT_LT((first - reference(w1, Transpose::kYes, dy1, Transpose::kNo)).cwiseAbs().maxCoeff(), 1e-3f);
  EXPECT_LT((second - reference(w2, Transpose::kYes, dy2, Transpose::kNo)).cwiseAbs().maxCoeff(), 1e-3f);
  gemm(w1, Transpose::kYes, dy1, Transpose::kNo, again, GemmLibrary::kOneDnnMatmul);
  EXPECT_EQ(first, again);
}

TEST(Gemm, NetworkShapesMatchTheProduct) {
  // A 400-300 layer's forward product on a batch of 256, and a single-output layer's.
  const Matrix w = random(300, 400, 3), x = random(400, 256, 4), v = random(1, 300, 5);
  Matrix y, q;
  gemm(w, Transpose::kNo, x, Transpose::kNo, y);
  EXPECT_LT((y - reference(w, Transpose::kNo, x, Transpose::kNo)).cwiseAbs().maxCoeff(), 1e-3f);
  gemm(v, Transpose::kNo, y, Transpose::kNo, q);
  EXPECT_LT((q - reference(v, Transpose::kNo, y, Transpose::kNo)).cwiseAbs().maxCoeff(), 1e-2f);
}

TEST(Gemm, OverwritesWhatTheOutputHeld) {
  const Matrix a = random(8, 5, 6), b = random(5, 4, 7);
  Matrix c = Matrix::Constant(8, 4, 1e6f);
  gemm(a, Transpose::kNo, b, Transpose::kNo, c);
  EXPECT_LT((c - reference(a, Transpose::kNo, b, Transpose::kNo)).cwiseAbs().maxCoeff(), 1e-5f);
}

TEST(Gemm, EmptyInnerDimensionGivesZeros) {
  const Matrix a(4, 0), b(0, 3);
  Matrix c = Matrix::Constant(4, 3, 7.0f);
  gemm(a, Transpose::kNo, b, Transpose::kNo, c);
  EXPECT_EQ(c, Matrix::Zero(4, 3));
}

TEST(Gemm, MismatchedInnerDimensionsAreRejected) {
  const Matrix a = random(4, 5, 8), b = random(6, 3, 9);
  Matrix c;
  try {
    gemm(a, Transpose::kNo, b, Transpose::kNo, c);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("5 rows, got 6"), std::string::npos) << e.what();
  }
}

TEST(Gemm, AnOutputThatIsAnInputIsRejected) {
  Matrix a = random(4, 4, 12);
  const Matrix b = random(4, 4, 13);
  const Matrix before = a;
  EXPECT_THROW(gemm(a, Transpose::kNo, b, Transpose::kNo, a), InvalidInput);
  EXPECT_EQ(a, before);  // untouched
}

void expect_same_bits_on_another_thread(const Matrix& a, Transpose op_a, const Matrix& b, Transpose op_b) {
  Matrix here, there;
  gemm(a, op_a, b, op_b, here);
  std::thread other([&] { gemm(a, op_a, b, op_b, there); });
  other.join();
  EXPECT_EQ(here, there);
}

// Sync mode's bit-for-bit guarantee needs the same bits whichever thread computes a product.
TEST(Gemm, SameBitsOnAnotherThread) {
  const Matrix a = random(300, 400, 10), b = random(400, 256, 11), dy = random(300, 256, 15),
               v = random(1, 300, 16), h = random(300, 256, 17);
  expect_same_bits_on_another_thread(a, Transpose::kYes, a, Transpose::kNo);  // 400 x 400
  // One product on each library (RunsOnTheLibraryItPicks checks the picks).
  expect_same_bits_on_another_thread(a, Transpose::kNo, b, Transpose::kNo);   // forward: sgemm
  expect_same_bits_on_another_thread(a, Transpose::kYes, dy, Transpose::kNo);  // input gradient: matmul
  expect_same_bits_on_another_thread(v, Transpose::kNo, h, Transpose::kNo);   // output layer: OpenBLAS
}

}  // namespace
}  // namespace tla
