#include "tla_core/common/archive.h"

#include <gtest/gtest.h>

#include <limits>

#include "tla_core/common/error.h"

namespace tla {
namespace {

TEST(Archive, ValuesComeBackAsTheyWereWritten) {
  ArchiveWriter out;
  out.tag("part");
  out.u64(std::numeric_limits<std::uint64_t>::max());
  out.i64(-5);
  out.f64(0.1);
  out.f32(-0.0f);
  out.boolean(true);
  out.string(std::string("a\0b", 3));
  out.floats({1.5f, std::numeric_limits<float>::denorm_min()});
  const Matrix m = Matrix::Random(3, 2);
  out.matrix(m);
  out.vector(Vector::Constant(4, 2.0f));

  ArchiveReader in(out.bytes(), "test");
  in.expect("part");
  EXPECT_EQ(in.u64(), std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(in.i64(), -5);
  EXPECT_EQ(in.f64(), 0.1);
  const float zero = in.f32();
  EXPECT_TRUE(zero == 0.0f && std::signbit(zero));
  EXPECT_TRUE(in.boolean());
  EXPECT_EQ(in.string(), std::string("a\0b", 3));
  EXPECT_EQ(in.floats(), (std::vector<float>{1.5f, std::numeric_limits<float>::denorm_min()}));
  EXPECT_EQ(in.matrix(), m);
  EXPECT_EQ(in.vector(), Vector::Constant(4, 2.0f));
  EXPECT_TRUE(in.done());
  EXPECT_NO_THROW(in.expect_done());
}

// Every cut of a valid archive is reported as truncated, naming its source, never read past.
TEST(Archive, EveryTruncationIsReportedWithItsSource) {
  ArchiveWriter out;
  out.tag("part");
  out.string("some text");
  out.floats({1.0f, 2.0f, 3.0f});
  out.matrix(Matrix::Ones(2, 2));
  const std::string bytes = out.bytes();
  for (std::size_t cut = 0; cut < bytes.size(); ++cut) {
    ArchiveReader in(std::string_view(bytes).substr(0, cut), "resume/step_5/state.bin");
    try {
      in.expect("part");
      in.string();
      in.floats();
      in.matrix();
      FAIL() << "a cut at " << cut << " read through";
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find("resume/step_5/state.bin"), std::string::npos) << e.what();
    }
  }
}

TEST(Archive, AWrongSectionIsNamed) {
  ArchiveWriter out;
  out.tag("sim");
  ArchiveReader in(out.bytes(), "state.bin");
  try {
    in.expect("learner");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("expected section 'learner', found 'sim'"), std::string::npos) << e.what();
  }
}

TEST(Archive, LeftoverBytesAndBadBooleansAreErrors) {
  ArchiveWriter out;
  out.u64(7);
  out.u64(1);
  ArchiveReader in(out.bytes(), "x");
  EXPECT_THROW(in.boolean(), InvalidInput);  // 7 is not a boolean
  EXPECT_THROW(in.expect_done(), InvalidInput);
}

TEST(Archive, AHugeCountIsRejectedBeforeAllocating) {
  ArchiveWriter out;
  out.u64(std::uint64_t{1} << 60);  // a count no archive holds
  ArchiveReader in(out.bytes(), "x");
  EXPECT_THROW(in.floats(), InvalidInput);
}

}  // namespace
}  // namespace tla
