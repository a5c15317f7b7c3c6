// SimRip tests — the reach map: seeded points inside the arm's reach are looked at, touched and
// grasped as the truth bears out; points beyond it fail with the inverse kinematics' reason;
// the grid and the report count what they should.
#include <random>

#include <gtest/gtest.h>

#include "soak/reach_report.hpp"
#include "tests/temp_folder.hpp"

namespace simrip {
namespace {

TEST(ReachMapTest, SeededPointsWithinTheReachAreLookedAtFromAboveTouchedAndGrasped) {
  testing::TempFolder folder("reach-map");
  std::mt19937_64 rng(1717);
  std::uniform_real_distribution<double> x(-0.24, -0.06), y(-0.18, 0.18);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::Vector2d at(x(rng), y(rng));
    const ReachPoint point = MapReachAt(at, folder.path());
    EXPECT_TRUE(point.look.ok) << at.transpose() << ": " << point.look.why;
    EXPECT_LE(point.look_off_vertical, kMaxLookOffVertical) << at.transpose();
    EXPECT_TRUE(point.touch.ok) << at.transpose() << ": " << point.touch.why;
    EXPECT_TRUE(point.grasp.ok) << at.transpose() << ": " << point.grasp.why;
    EXPECT_GT(point.touch.seconds, 0.0);
  }
}

TEST(ReachMapTest, BeyondTheReachAndTooNearTheShoulderTheActsFailSayingWhy) {
  testing::TempFolder folder("reach-map");
  // 1.04 m from the post: joint 5, 0.18 m over the fingers, is farther than the 0.92 m the
  // upper arm and forearm span. 0.11 m in front of the post, at the table's edge, the grasp
  // would fold the elbow past its limit: the wrist 0.127 m from the shoulder, the fold 0.136 m.
  const ReachPoint far = MapReachAt({0.40, 0.40}, folder.path());
  EXPECT_FALSE(far.touch.ok);
  EXPECT_NE(far.touch.why.find("out of reach: "), std::string::npos) << far.touch.why;
  EXPECT_NE(far.grasp.why.find("out of reach: "), std::string::npos) << far.grasp.why;
  const ReachPoint near = MapReachAt({-0.44, 0.0}, folder.path());
  EXPECT_NE(near.grasp.why.find("too near the shoulder: "), std::string::npos) << near.grasp.why;
  // The touch's probe, 3 cm higher at the fingertips, lies within a millimetre of the fold.
  EXPECT_FALSE(near.touch.ok);
  EXPECT_NE(near.touch.why.find("probe: "), std::string::npos) << near.touch.why;
}

TEST(ReachMapTest, TheGridCoversItsAreaRowByRow) {
  const std::vector<Eigen::Vector2d> grid = ReachGrid(-0.40, 0.20, 0.45, 0.05);
  ASSERT_EQ(grid.size(), 13u * 19u);
  EXPECT_TRUE(grid.front().isApprox(Eigen::Vector2d(-0.40, -0.45)));
  EXPECT_TRUE(grid.back().isApprox(Eigen::Vector2d(0.20, 0.45)));
  EXPECT_NEAR(grid[19].x(), -0.35, 1e-12);  // the second row
}

TEST(ReachMapTest, TheReportCountsEachActByAreaAndLikeReasonsTogether) {
  ReachPoint inside, far, unseen;
  inside.at = {-0.2, 0.0};
  inside.look.ok = inside.touch.ok = inside.grasp.ok = true;
  far.at = {0.1, 0.3};
  far.look.ok = true;
  far.touch.why = "out of reach: 0.120 m too far";
  far.grasp.why = "out of reach: 0.110 m too far";
  unseen.at = {0.1, 0.0};
  unseen.look.why = "cannot turn the camera to it: 50 degrees off vertical";
  unseen.touch.ok = unseen.grasp.ok = true;
  EXPECT_TRUE(Reached(inside));
  EXPECT_FALSE(Reached(unseen));
  const std::string report = FormatReachMap({inside, far, unseen});
  EXPECT_NE(report.find("| all | 3 |  66.7% |  66.7% |  66.7% |  33.3% |"), std::string::npos) << report;
  EXPECT_NE(report.find("| middle, x >= 0 | 2 |  50.0% |  50.0% |  50.0% |   0.0% |"), std::string::npos) << report;
  EXPECT_NE(report.find("  1  touch: out of reach: # m too far\n"), std::string::npos) << report;
  EXPECT_NE(report.find("  1  look: cannot turn the camera to it: # degrees off vertical\n"), std::string::npos) << report;
}

}  // namespace
}  // namespace simrip
