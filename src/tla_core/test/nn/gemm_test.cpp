#include "tla_core/nn/gemm.h"

#include <gtest/gtest.h>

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

// gemm without a library runs the one gemm_library names: the same bits as asking for it. The
// shapes are ones on which the libraries round differently (with inner dimensions up to about
// 300 the three often agree to the bit), so the wrong library would show. Not every pair
// differs on every machine: without AVX-512, oneDNN's matmul runs on its sgemm kernels, the
// same bits, and a choice between two libraries that agree cannot change a result. So each
// case asks that some other library rounds differently, and that the pick is not it.
TEST(Gemm, RunsOnTheLibraryItPicks) {
  const Matrix w = random(300, 400, 13), x = random(400, 256, 14), tall = random(1000, 300, 15),
               dy = random(1000, 256, 16), v = random(2, 300, 17), h = random(300, 256, 18);
  struct Case {
    const Matrix& a;
    Transpose op_a;
    const Matrix& b;
    Transpose op_b;
    GemmLibrary expected;
  };
  const Case cases[] = {{w, Transpose::kNo, x, Transpose::kNo, kWide},
                        {tall, Transpose::kYes, dy, Transpose::kNo, kInputGradient},
                        {v, Transpose::kNo, h, Transpose::kNo, kNarrowOutput}};
  for (const Case& c : cases) {
    ASSERT_EQ(gemm_library(c.a, c.op_a, c.b, c.op_b), c.expected);
    Matrix picked, asked;
    gemm(c.a, c.op_a, c.b, c.op_b, picked);
    gemm(c.a, c.op_a, c.b, c.op_b, asked, c.expected);
    EXPECT_EQ(picked, asked) << "library " << static_cast<int>(c.expected);
    int rounding_differently = 0;
    for (const GemmLibrary other : kLibraries) {
      if (other == c.expected) continue;
      Matrix elsewhere;
      gemm(c.a, c.op_a, c.b, c.op_b, elsewhere, other);
      if (elsewhere != asked) ++rounding_differently;
    }
    EXPECT_GE(rounding_differently, 1) << "no library rounds differently from " << static_cast<int>(c.expected)
                                       << " on this shape, so the test cannot tell them apart";
  }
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
