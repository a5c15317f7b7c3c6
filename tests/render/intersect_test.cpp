#include "render/intersect.hpp"

#include <random>

#include <gtest/gtest.h>

namespace simrip::render {
namespace {

using V = Eigen::Vector3d;

TEST(IntersectSphereTest, EntersAtTheNearSideCountingDirectionLengths) {
  const auto hit = IntersectSphere({{0, 0, -5}, {0, 0, 2}}, {0, 0, 0}, 1.0, 0.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 2.0, 1e-12);  // 4 m at 2 m per unit of t
  EXPECT_NEAR((hit->normal - V(0, 0, -1)).norm(), 0.0, 1e-12);
  const auto offset = IntersectSphere({{0.6, 0, -5}, {0, 0, 1}}, {0, 0, 0}, 1.0, 0.0);
  ASSERT_TRUE(offset);
  EXPECT_NEAR(offset->t, 5.0 - 0.8, 1e-12);
  EXPECT_NEAR((offset->normal - V(0.6, 0, -0.8)).norm(), 0.0, 1e-12);
}

TEST(IntersectSphereTest, MissesWhenPastInsideAwayOrClipped) {
  EXPECT_FALSE(IntersectSphere({{1.001, 0, -5}, {0, 0, 1}}, {0, 0, 0}, 1.0, 0.0));  // passes beside
  EXPECT_FALSE(IntersectSphere({{0, 0, 5}, {0, 0, 1}}, {0, 0, 0}, 1.0, 0.0));       // points away
  EXPECT_FALSE(IntersectSphere({{0, 0, 0.5}, {0, 0, 1}}, {0, 0, 0}, 1.0, 0.0));     // starts inside
  EXPECT_FALSE(IntersectSphere({{0, 0, -5}, {0, 0, 1}}, {0, 0, 0}, 1.0, 4.5));      // entry before t_min
  EXPECT_FALSE(IntersectSphere({{0, 0, -5}, {0, 0, 1}}, {0, 0, 0}, 0.0, 0.0));      // no radius
}

TEST(IntersectBoxTest, EntersThroughTheFaceItCrossesLast) {
  const V half(1, 2, 3);
  const auto front = IntersectBox({{-5, 0, 0}, {1, 0, 0}}, half, 0.0);
  ASSERT_TRUE(front);
  EXPECT_NEAR(front->t, 4.0, 1e-12);
  EXPECT_EQ(front->normal, V(-1, 0, 0));
  // Crosses x = -1 at t = 2 but is still outside |y| <= 2 until t = 3: enters through -y.
  const auto side = IntersectBox({{-1.2, -5, 0}, {0.1, 1, 0}}, half, 0.0);
  ASSERT_TRUE(side);
  EXPECT_NEAR(side->t, 3.0, 1e-12);
  EXPECT_EQ(side->normal, V(0, -1, 0));
  const auto top = IntersectBox({{0.5, 0.5, 10}, {0, 0, -0.5}}, half, 0.0);
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->t, 14.0, 1e-12);
  EXPECT_EQ(top->normal, V(0, 0, 1));
}

TEST(IntersectBoxTest, MissesWhenPastParallelInsideOrClipped) {
  const V half(1, 2, 3);
  EXPECT_FALSE(IntersectBox({{-5, 2.01, 0}, {1, 0, 0}}, half, 0.0));     // parallel, outside the y slab
  EXPECT_FALSE(IntersectBox({{-5, 2.0, 0}, {1, 0, 0}}, half, 0.0));      // along the face plane itself
  EXPECT_FALSE(IntersectBox({{-5, 0, 0}, {1, 1, 0}}, half, 0.0));        // leaves y before reaching x
  EXPECT_FALSE(IntersectBox({{0, 0, 0}, {1, 0, 0}}, half, 0.0));         // starts inside
  EXPECT_FALSE(IntersectBox({{-5, 0, 0}, {1, 0, 0}}, half, 4.0));        // entry at t_min
  EXPECT_FALSE(IntersectBox({{-5, 0, 0}, {1, 0, 0}}, V(1, 0, 3), 0.0));  // flat
}

TEST(IntersectCylinderTest, EntersThroughTheSideOrACap) {
  const auto side = IntersectCylinder({{-5, 0, 1}, {1, 0, 0}}, 1.0, 2.0, 0.0);
  ASSERT_TRUE(side);
  EXPECT_NEAR(side->t, 4.0, 1e-12);
  EXPECT_NEAR((side->normal - V(-1, 0, 0)).norm(), 0.0, 1e-12);
  const auto cap = IntersectCylinder({{0.5, 0.5, 5}, {0, 0, -1}}, 1.0, 2.0, 0.0);
  ASSERT_TRUE(cap);
  EXPECT_NEAR(cap->t, 3.0, 1e-12);
  EXPECT_EQ(cap->normal, V(0, 0, 1));
  // In the tube from t = 1.5, but below the bottom cap until t = 2, at x = -0.5.
  const auto bottom = IntersectCylinder({{-2.5, 0, -4}, {1, 0, 1}}, 1.0, 2.0, 0.0);
  ASSERT_TRUE(bottom);
  EXPECT_NEAR(bottom->t, 2.0, 1e-12);
  EXPECT_EQ(bottom->normal, V(0, 0, -1));
}

TEST(IntersectCylinderTest, MissesPastTheRimInsideOrClipped) {
  // Above the top when over the tube, outside the tube when down to the top: a corner miss.
  EXPECT_FALSE(IntersectCylinder({{-5, 0, 3}, {1, 0, -0.1}}, 1.0, 2.0, 0.0));
  EXPECT_FALSE(IntersectCylinder({{1.01, 0, 5}, {0, 0, -1}}, 1.0, 2.0, 0.0));  // parallel, outside
  EXPECT_FALSE(IntersectCylinder({{-5, 0, 2.0}, {1, 0, 0}}, 1.0, 2.0, 0.0));   // in the cap's plane
  EXPECT_FALSE(IntersectCylinder({{0, 0, 0}, {1, 0, 0}}, 1.0, 2.0, 0.0));      // starts inside
  EXPECT_FALSE(IntersectCylinder({{-5, 0, 0}, {1, 0, 0}}, 1.0, 2.0, 4.0));     // entry at t_min
}

//! How far p is inside the shape (negative outside): the margin to its nearest face.
double SphereDepth(const V& p) { return 0.7 - p.norm(); }
double BoxDepth(const V& p, const V& half) { return (half - p.cwiseAbs()).minCoeff(); }
double CylinderDepth(const V& p, double r, double h) { return std::min(r - p.head<2>().norm(), h - std::abs(p.z())); }

TEST(IntersectPropertyTest, HitsLieOnTheSurfaceFacingTheRayAndMissesNeverEnter) {
  std::mt19937 rng(7);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const V half(0.3, 0.5, 0.7);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const V origin = V(gauss(rng), gauss(rng), gauss(rng)).normalized() * 3.0;  // outside all three
    const V aim(0.8 * unit(rng), 0.8 * unit(rng), 0.8 * unit(rng));
    const Ray ray{origin, (aim - origin) * (0.5 + 0.5 * (unit(rng) + 1.0))};
    const auto check = [&](const std::optional<Hit>& hit, auto depth) {
      if (hit) {
        ++hits;
        const V p = ray.origin + hit->t * ray.direction;
        EXPECT_NEAR(depth(p), 0.0, 1e-9);
        EXPECT_NEAR(hit->normal.norm(), 1.0, 1e-9);
        EXPECT_LT(hit->normal.dot(ray.direction), 0.0);
        EXPECT_LT(depth(ray.origin + (hit->t - 1e-6) * ray.direction), 1e-12);
      } else {
        for (double t = 0.0; t < 6.0; t += 1e-3) EXPECT_LT(depth(ray.origin + t * ray.direction), 1e-6);
      }
    };
    check(IntersectSphere(ray, V::Zero(), 0.7, 0.0), SphereDepth);
    check(IntersectBox(ray, half, 0.0), [&](const V& p) { return BoxDepth(p, half); });
    check(IntersectCylinder(ray, 0.6, 0.4, 0.0), [](const V& p) { return CylinderDepth(p, 0.6, 0.4); });
  }
  EXPECT_GT(hits, 2000);  // the aim points are inside or near all three: most rays hit
}

}  // namespace
}  // namespace simrip::render
