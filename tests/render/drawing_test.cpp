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

}  // namespace
}  // namespace simrip::render
