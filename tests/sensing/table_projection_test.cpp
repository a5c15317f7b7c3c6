// SimRip — table-plane projection: rays cut with planes, and the object's height corrected for.
#include "sensing/table_projection.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace simrip::sensing {
namespace {

struct Oblique {
  render::Intrinsics k = render::IntrinsicsFromHorizontalFov(640, 480, 1.0);
  Eigen::Isometry3d X_WC = *render::LookAt({-0.5, 0.0, 0.5}, {0.1, 0.0, 0.0});
};

TEST(TableProjectionTest, APixelsRayMeetsThePlaneWhereThePointProjects) {
  const Oblique cam;
  const Eigen::Vector3d p_W(0.2, -0.1, 0.03);
  const Eigen::Vector2d uv = *render::Project({cam.k, cam.X_WC}, p_W);
  const auto hit = PixelOnPlane(cam.k, cam.X_WC, uv.x(), uv.y(), 0.03);
  ASSERT_TRUE(hit.has_value());
  EXPECT_LT((*hit - p_W).norm(), 1e-9);
  EXPECT_FALSE(PixelOnPlane(cam.k, cam.X_WC, uv.x(), 0.0, 0.6).has_value()) << "a plane above the eye is behind it";
}

TEST(TableProjectionTest, ABallsCentreComesFromItsSilhouetteNotTheTable) {
  const Oblique cam;
  const double radius = 0.03;
  const Eigen::Vector3d centre_W(0.25, 0.1, radius);
  const Eigen::Vector2d uv = *render::Project({cam.k, cam.X_WC}, centre_W);
  // The silhouette's pixel area: π r² across the line of sight, over distance² · cos³θ.
  const Eigen::Vector3d ray_C = render::PixelRay(cam.k, uv.x(), uv.y());
  const double distance = (cam.X_WC.inverse() * centre_W).norm(), cos_theta = 1.0 / ray_C.norm();
  RegionFeatures ball;
  ball.shape = Shape::kRound;
  ball.region.centroid = {uv.x(), uv.y()};
  ball.region.area = static_cast<int>(std::lround(std::numbers::pi * radius * radius * cam.k.fx * cam.k.fy /
                                                  (distance * distance * std::pow(cos_theta, 3))));
  const auto object = ProjectToTable(ball, cam.k, cam.X_WC);
  ASSERT_TRUE(object.has_value());
  EXPECT_NEAR(object->size, 2.0 * radius, 1e-3);
  EXPECT_LT((object->p_WO - centre_W).norm(), 1e-3);
  // Cut at the table instead, the same ray lands a slope times the radius beyond the ball.
  const Eigen::Vector3d naive = *PixelOnPlane(cam.k, cam.X_WC, uv.x(), uv.y(), 0.0);
  EXPECT_GT((naive - centre_W).head<2>().norm(), 0.02);
}

}  // namespace
}  // namespace simrip::sensing
