#include "render/screen_rect.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace simrip::render {
namespace {

BoxCorners Corners(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  BoxCorners corners;
  for (int i = 0; i < 8; ++i) {
    corners[i] = Eigen::Vector3d((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
  }
  return corners;
}

const Intrinsics kK{321, 241, 200.0, 200.0, 160.0, 120.0};

TEST(ScreenRectTest, BoxAheadCoversItsNearFacesProjection) {
  // Near face at z = 4 spans +-1 m: +-50 px about the principal point; the far face is smaller.
  const auto rect = ScreenRect(Corners({-1, -0.5, 4}, {1, 0.5, 6}), kK);
  ASSERT_TRUE(rect);
  EXPECT_EQ(rect->col0, 110);
  EXPECT_EQ(rect->col1, 210);
  EXPECT_EQ(rect->row0, 95);
  EXPECT_EQ(rect->row1, 145);
}

TEST(ScreenRectTest, WidensFractionalEdgesToWholePixels) {
  const auto rect = ScreenRect(Corners({0.101, 0.101, 2}, {0.199, 0.199, 2.5}), kK);
  ASSERT_TRUE(rect);  // u from 168.08 (far face) to 179.9 (near face)
  EXPECT_EQ(rect->col0, 168);
  EXPECT_EQ(rect->col1, 180);
}

TEST(ScreenRectTest, ClampsToTheImageAndDropsWhatIsOffIt) {
  const auto big = ScreenRect(Corners({-10, -10, 1}, {10, 10, 2}), kK);
  ASSERT_TRUE(big);
  EXPECT_EQ(big->col0, 0);
  EXPECT_EQ(big->col1, 320);
  EXPECT_EQ(big->row0, 0);
  EXPECT_EQ(big->row1, 240);
  EXPECT_FALSE(ScreenRect(Corners({5, -0.1, 1}, {6, 0.1, 2}), kK));             // right of the image
  EXPECT_FALSE(ScreenRect(Corners({-1, -1, -3}, {1, 1, -1}), kK));              // behind
  EXPECT_FALSE(ScreenRect(Corners({-1, -1, -3}, {1, 1, kNearDepth / 2}), kK));  // behind the near plane
}

TEST(ScreenRectTest, ClipsABoxThatStraddlesTheEyeAtTheNearPlane) {
  // x in [0.2, 0.4] from z = 1 down to the near plane: from u = 200 out to far right;
  // y in [-0.1, 0.1] spreads over every row as z shrinks.
  const auto rect = ScreenRect(Corners({0.2, -0.1, -1}, {0.4, 0.1, 1}), kK);
  ASSERT_TRUE(rect);
  EXPECT_EQ(rect->col0, 200);
  EXPECT_EQ(rect->col1, 320);
  EXPECT_EQ(rect->row0, 0);
  EXPECT_EQ(rect->row1, 240);
}

}  // namespace
}  // namespace simrip::render
