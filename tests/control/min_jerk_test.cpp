// SimRip — tests of the minimum-jerk profile and path.
#include "control/min_jerk.hpp"

#include <gtest/gtest.h>

namespace simrip {
namespace {

TEST(MinJerkTest, StartsAndEndsAtRestAndRisesMonotonically) {
  EXPECT_DOUBLE_EQ(MinJerk(0.0, 2.0), 0.0);
  EXPECT_DOUBLE_EQ(MinJerk(2.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(MinJerk(5.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(MinJerk(1.0, 2.0), 0.5);
  const double h = 1e-5;
  EXPECT_NEAR((MinJerk(h, 2.0) - MinJerk(0.0, 2.0)) / h, 0.0, 1e-6);
  EXPECT_NEAR((MinJerk(2.0, 2.0) - MinJerk(2.0 - h, 2.0)) / h, 0.0, 1e-6);
  for (double t = 0.0; t < 2.0; t += 0.01) EXPECT_LE(MinJerk(t, 2.0), MinJerk(t + 0.01, 2.0));
  // Peak speed of minimum jerk is 15/8 of the mean speed.
  EXPECT_NEAR((MinJerk(1.0 + h, 2.0) - MinJerk(1.0 - h, 2.0)) / (2 * h), 15.0 / 8.0 / 2.0, 1e-6);
}

TEST(MinJerkTest, PathTurnsTheApproachAlongWithThePoint) {
  const ReachTarget a{{0, 0, 0}, Eigen::Vector3d(0, 0, -1), std::nullopt};
  const ReachTarget b{{1, 0, 0}, Eigen::Vector3d(1, 0, 0), std::nullopt};
  const CartesianPath path(a, b, 1.0);
  const ReachTarget mid = path.At(0.5);
  EXPECT_NEAR(mid.position.x(), 0.5, 1e-12);
  EXPECT_NEAR(mid.approach->dot(Eigen::Vector3d(1, 0, -1).normalized()), 1.0, 1e-9);
  EXPECT_TRUE(path.At(1.0).approach->isApprox(Eigen::Vector3d(1, 0, 0)));
}

TEST(MinJerkTest, PathTurnsTheFingersRollAlongTheWayNotAtItsStart) {
  // A look leaves the fingers closing along x; the put's carry wants them along y. Asked of
  // the first tick, that quarter turn flung a held block off the table.
  const Eigen::Vector3d down(0, 0, -1);
  const ReachTarget a{{0, 0, 0}, down, Eigen::Vector3d(1, 0, 0)};
  const ReachTarget b{{0.2, 0, 0}, down, Eigen::Vector3d(0, 1, 0)};
  const CartesianPath path(a, b, 1.0);
  EXPECT_TRUE(path.At(0.0).closing_axis->isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_NEAR(path.At(0.5).closing_axis->dot(Eigen::Vector3d(1, 1, 0).normalized()), 1.0, 1e-9);
  EXPECT_TRUE(path.At(1.0).closing_axis->isApprox(Eigen::Vector3d(0, 1, 0)));
  for (double t = 0.0; t <= 1.0; t += 0.1) {
    EXPECT_NEAR(path.At(t).approach->dot(down), 1.0, 1e-9) << "the approach stays as both ends have it";
  }
  // The fingers are symmetric: closing along −y is the same grip, and no turn at all.
  const ReachTarget flipped{{0.2, 0, 0}, down, Eigen::Vector3d(0, -1, 0)};
  const ReachTarget along_y{{0, 0, 0}, down, Eigen::Vector3d(0, 1, 0)};
  EXPECT_TRUE(CartesianPath(along_y, flipped, 1.0).At(0.5).closing_axis->isApprox(Eigen::Vector3d(0, 1, 0)));
}

}  // namespace
}  // namespace simrip
