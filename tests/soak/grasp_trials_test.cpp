// SimRip — grasps over the shared workspace in the plant: seeded tokens of the soak's sizes,
// shapes and masses, grasped, carried at least 15 cm and put down, the truth judging; and the
// report that sums the trials by shape and size.
#include "soak/grasp_trials.hpp"

#include <gtest/gtest.h>

#include "robot/arm_model.hpp"
#include "soak/grasp_report.hpp"

namespace simrip {
namespace {

TEST(GraspTrialsTest, TokensAnywhereInTheWorkspaceAreHeldCarriedAndSetDownWhereTheyWerePut) {
  int balls = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const GraspTrial trial = RunGraspTrial(seed);
    SCOPED_TRACE("table " + std::to_string(seed));
    EXPECT_EQ(trial.failed, "");
    EXPECT_TRUE(trial.held);
    EXPECT_FALSE(trial.dropped);
    EXPECT_LE(trial.landed_off, 0.02);
    EXPECT_GE((trial.to - trial.at).norm(), 0.15);
    EXPECT_GE(trial.at.x(), kWorkspaceXMin);
    EXPECT_LE(trial.at.x(), kWorkspaceXMax);
    balls += trial.ball;
  }
  EXPECT_GT(balls, 0);
  EXPECT_LT(balls, 10);
}

TEST(GraspReportTest, TrialsAreCountedByShapeAndSizeAndTheWrongOnesSayWhy) {
  GraspTrial block;
  block.size = 0.035;
  block.held = true;
  GraspTrial dropped_ball = block;
  dropped_ball.ball = true;
  dropped_ball.size = 0.052;
  dropped_ball.dropped = true;
  GraspTrial failed = block;
  failed.failed = "grasp: closed on nothing";
  failed.held = false;
  const std::string text = FormatGraspReport({{1, block}, {2, dropped_ball}, {3, failed}});
  EXPECT_NE(text.find("| all | 3 | 1 (33.3%) | 1 | 0 | 1 |"), std::string::npos) << text;
  EXPECT_NE(text.find("| blocks 3-4 cm | 2 | 1 (50.0%) | 1 | 0 | 0 |"), std::string::npos) << text;
  EXPECT_NE(text.find("| balls 5-6 cm | 1 | 0 (0.0%) | 0 | 0 | 1 |"), std::string::npos) << text;
  EXPECT_NE(text.find("table 2: a 5.2 cm ball"), std::string::npos) << text;
  EXPECT_NE(text.find("dropped while carried"), std::string::npos) << text;
  EXPECT_NE(text.find("table 3: a 3.5 cm block of 0.00 kg at (0.00, 0.00), put at (0.00, 0.00): grasp: closed on nothing"),
            std::string::npos)
      << text;
}

}  // namespace
}  // namespace simrip
