#include "tla_core/run/checkpoint_assembly.h"

#include <gtest/gtest.h>

namespace tla {
namespace {

StepRecord record(std::uint64_t total_step, bool ends_episode) {
  StepRecord r;
  r.total_step = total_step;
  r.truncated = ends_episode;
  return r;
}

TEST(CheckpointAssembly, IsDueAtTheFirstEpisodeEndAfterEachPeriodAndWaitsForEveryPart) {
  CheckpointAssembly assembly(500, 3000);
  assembly.learned(record(399, true));  // an episode ends at 400 < 500
  EXPECT_FALSE(assembly.pending());
  assembly.learned(record(550, false));
  EXPECT_FALSE(assembly.pending());
  assembly.learned(record(599, true));  // the first episode end at or after 500
  ASSERT_TRUE(assembly.pending());
  EXPECT_EQ(*assembly.pending(), 600u);
  EXPECT_TRUE(assembly.holds(600));
  EXPECT_FALSE(assembly.holds(599));

  EXPECT_FALSE(assembly.complete(7));
  EXPECT_NE(assembly.missing(7).find("the sim's part"), std::string::npos);
  assembly.add_sim_part(600, 8, "sim at 600");
  EXPECT_FALSE(assembly.complete(7));  // one episode summary still on its way
  EXPECT_NE(assembly.missing(7).find("7 of 8"), std::string::npos);
  const auto complete = assembly.complete(8);
  ASSERT_TRUE(complete);
  EXPECT_EQ(complete->step, 600u);
  EXPECT_EQ(complete->sim_state, "sim at 600");
  assembly.written();
  EXPECT_FALSE(assembly.pending());
  EXPECT_FALSE(assembly.holds(600));
  assembly.learned(record(799, true));  // next at 1000
  EXPECT_FALSE(assembly.pending());
  assembly.learned(record(999, true));
  ASSERT_TRUE(assembly.pending());
  EXPECT_EQ(*assembly.pending(), 1000u);
}

TEST(CheckpointAssembly, TheSimsPartMayComeFirst) {
  CheckpointAssembly assembly(500, 3000);
  assembly.add_sim_part(600, 3, "early");
  assembly.learned(record(599, true));
  ASSERT_TRUE(assembly.complete(3));
  EXPECT_EQ(assembly.complete(3)->sim_state, "early");
}

TEST(CheckpointAssembly, NoneAtTheRunsEndOrWithoutAPeriod) {
  CheckpointAssembly at_end(500, 3000);
  at_end.learned(record(2999, true));
  EXPECT_FALSE(at_end.pending());
  CheckpointAssembly never(0, 3000);
  never.learned(record(599, true));
  EXPECT_FALSE(never.pending());
}

TEST(CheckpointAssembly, AResumedRunTakesTheNextOne) {
  CheckpointAssembly assembly(500, 3000);
  assembly.resumed_at(1000);
  assembly.learned(record(1199, true));
  EXPECT_FALSE(assembly.pending());
  assembly.learned(record(1599, true));
  ASSERT_TRUE(assembly.pending());
  EXPECT_EQ(*assembly.pending(), 1600u);
}

}  // namespace
}  // namespace tla
