#include "render/drawing.hpp"

#include <gtest/gtest.h>

#include "render/intersect.hpp"

namespace simrip::render {
namespace {

TEST(MakeTableTest, TopFaceIsTheWorldsZeroPlane) {
  const Primitive table = MakeTable({0.9, 1.2, 0.05}, {10, 20, 30});
  const Box& box = std::get<Box>(table.shape);
  EXPECT_EQ(table.color, (Rgb{10, 20, 30}));
  EXPECT_EQ(box.size, Eigen::Vector3d(0.9, 1.2, 0.05));
  EXPECT_TRUE(box.X_WP.linear().isIdentity());
  // A ray dropped onto the table from z = 1 meets its top at z = 0, and the far side of the
  // table (x = 0.44 < 0.45) too; just beyond the edge it misses.
  for (double x : {0.0, 0.44}) {
    const Ray ray_P{box.X_WP.inverse() * Eigen::Vector3d(x, 0.3, 1.0), -Eigen::Vector3d::UnitZ()};
    const auto hit = IntersectBox(ray_P, box.size / 2.0, 0.0);
    ASSERT_TRUE(hit) << x;
    EXPECT_NEAR(hit->t, 1.0, 1e-12);
    EXPECT_EQ(hit->normal, Eigen::Vector3d::UnitZ());
  }
  const Ray beyond{box.X_WP.inverse() * Eigen::Vector3d(0.46, 0.0, 1.0), -Eigen::Vector3d::UnitZ()};
  EXPECT_FALSE(IntersectBox(beyond, box.size / 2.0, 0.0));
}

TEST(BoundsOfTest, EachShapesBoxHoldsItAndTouchesItOnEverySide) {
  const Eigen::Isometry3d X_WP = Eigen::Translation3d(0.1, -0.2, 0.3) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  const BoundingBox ball = BoundsOf({Sphere{Eigen::Vector3d(0.1, -0.2, 0.3), 0.04}, {}});
  EXPECT_TRUE(ball.X_WB.linear().isIdentity());
  EXPECT_EQ(ball.X_WB.translation(), Eigen::Vector3d(0.1, -0.2, 0.3));
  EXPECT_EQ(ball.half, Eigen::Vector3d::Constant(0.04));
  const BoundingBox box = BoundsOf({Box{X_WP, Eigen::Vector3d(0.02, 0.04, 0.06)}, {}});
  EXPECT_TRUE(box.X_WB.isApprox(X_WP));
  EXPECT_EQ(box.half, Eigen::Vector3d(0.01, 0.02, 0.03));
  const BoundingBox link = BoundsOf({Cylinder{X_WP, 0.03, 0.5}, {}});
  EXPECT_TRUE(link.X_WB.isApprox(X_WP));
  EXPECT_EQ(link.half, Eigen::Vector3d(0.03, 0.03, 0.25));
}

}  // namespace
}  // namespace simrip::render
