// SimRip tests — cast shadows: where a caster's shadow falls on the table and on other
// primitives, fully dark inside (ambient light only) and untouched outside, none from a
// primitive that does not cast, soft edges that widen with the caster's height, and frames
// that are the same bits on any number of threads.
#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "render/check.hpp"
#include "render/render.hpp"

namespace simrip::render {
namespace {

using V = Eigen::Vector3d;

constexpr double kAmbient = 0.3;
const Rgb kTable{180, 150, 120};
const Rgb kRed{200, 40, 40};
const Rgb kBlue{40, 60, 200};

//! Straight down on the table from 1.2 m, 640x480.
Camera Overhead() {
  return Camera{IntrinsicsFromHorizontalFov(641, 481, 1.0), LookAt(V(0.001, 0.0, 1.2), V::Zero()).value()};
}

//! The table lit from 45° above -x... +x: toward the light is (1, 0, 1).
Drawing Table(double softness = 0.0) {
  Drawing drawing;
  drawing.primitives.push_back(MakeTable({1.2, 1.2, 0.05}, kTable));
  drawing.light.toward_light_W = V(1.0, 0.0, 1.0);
  drawing.light.ambient = kAmbient;
  drawing.light.casts_shadows = true;
  drawing.light.softness = softness;
  return drawing;
}

cv::Vec3b Shaded(Rgb rgb, double intensity) {
  const auto channel = [intensity](std::uint8_t c) { return static_cast<std::uint8_t>(c * intensity + 0.5); };
  return {channel(rgb[2]), channel(rgb[1]), channel(rgb[0])};
}

//! The pixel that shows p_W.
cv::Vec3b At(const cv::Mat& image, const Camera& camera, const V& p_W) {
  const auto uv = Project(camera, p_W);
  if (!uv) throw std::logic_error("behind the camera");
  return image.at<cv::Vec3b>(static_cast<int>(std::lround(uv->y())), static_cast<int>(std::lround(uv->x())));
}

const double kLitTable = kAmbient + (1.0 - kAmbient) * std::sqrt(0.5);  // the table under a 45° light

TEST(ShadowTest, ABallsShadowOnTheTableIsAmbientInsideAndUntouchedOutside) {
  Drawing drawing = Table();
  drawing.primitives.push_back({Sphere{V(0.0, 0.0, 0.2), 0.05}, kRed});
  const Camera camera = Overhead();
  const cv::Mat image = Render(drawing, camera).value();
  // Along the light from the ball's centre, 0.2 m down to the table: 0.2 m toward -x.
  EXPECT_EQ(At(image, camera, V(-0.2, 0.0, 0.0)), Shaded(kTable, kAmbient));
  EXPECT_EQ(At(image, camera, V(-0.2, 0.03, 0.0)), Shaded(kTable, kAmbient));
  // The shadow is a 5 cm disc stretched along x by the light's slant: ±7 cm along x, ±5 cm across.
  EXPECT_EQ(At(image, camera, V(-0.2, 0.07, 0.0)), Shaded(kTable, kLitTable));
  EXPECT_EQ(At(image, camera, V(-0.3, 0.0, 0.0)), Shaded(kTable, kLitTable));
  EXPECT_EQ(At(image, camera, V(0.2, 0.2, 0.0)), Shaded(kTable, kLitTable));
  // The ball itself is lit as without shadows.
  drawing.light.casts_shadows = false;
  const cv::Mat unshadowed = Render(drawing, camera).value();
  EXPECT_EQ(At(image, camera, V(0.02, 0.0, 0.25)), At(unshadowed, camera, V(0.02, 0.0, 0.25)));
}

TEST(ShadowTest, OnlyPixelsInTheShadowChange) {
  Drawing drawing = Table();
  drawing.primitives.push_back({Sphere{V(0.1, -0.1, 0.15), 0.04}, kRed});
  const Camera camera = Overhead();
  const cv::Mat shadowed = Render(drawing, camera).value();
  drawing.light.casts_shadows = false;
  const cv::Mat plain = Render(drawing, camera).value();
  const V centre(0.1 - 0.15, -0.1, 0.0);  // the shadow's centre on the table
  int changed = 0;
  for (int row = 0; row < plain.rows; ++row) {
    for (int col = 0; col < plain.cols; ++col) {
      if (plain.at<cv::Vec3b>(row, col) == shadowed.at<cv::Vec3b>(row, col)) continue;
      ++changed;
      // The table point this pixel shows (straight down, so depth is 1.2 m).
      const Intrinsics& k = camera.intrinsics;
      const V p_W = camera.X_WC * V((col - k.cx) / k.fx * 1.2, (row - k.cy) / k.fy * 1.2, 1.2);
      const V offset = p_W - centre;
      // Inside the ellipse of semi-axes 4√2 cm along x and 4 cm across, with the margin of a
      // pixel (2 mm) and a texel of the map (2.5 mm).
      constexpr double kMargin = 0.0045;
      EXPECT_LE(std::pow(offset.x() / (0.04 * std::sqrt(2.0) + kMargin), 2) + std::pow(offset.y() / (0.04 + kMargin), 2), 1.0)
          << "pixel (" << col << ", " << row << ") changed, at " << p_W.transpose();
    }
  }
  EXPECT_GT(changed, 500);
}

TEST(ShadowTest, ABallShadowsTheTopOfTheBlockBelowItButABlockNeverShadowsItself) {
  Drawing drawing = Table();
  drawing.primitives.push_back({Box{Eigen::Isometry3d(Eigen::Translation3d(-0.1, 0.0, 0.05)), V(0.1, 0.1, 0.1)}, kBlue});
  drawing.primitives.push_back({Sphere{V(0.0, 0.0, 0.2), 0.03}, kRed});
  const Camera camera = Overhead();
  const cv::Mat image = Render(drawing, camera).value();
  const double lit_top = kAmbient + (1.0 - kAmbient) * std::sqrt(0.5);
  // The ball's shadow on the block's top (z = 0.1): 0.1 m toward -x of the ball.
  EXPECT_EQ(At(image, camera, V(-0.1, 0.0, 0.1)), Shaded(kBlue, kAmbient));
  EXPECT_EQ(At(image, camera, V(-0.12, 0.04, 0.1)), Shaded(kBlue, lit_top));
  // The block's own shadow falls on the table beyond its -x side: 0.1 m of it.
  EXPECT_EQ(At(image, camera, V(-0.2, 0.0, 0.0)), Shaded(kTable, kAmbient));
  EXPECT_EQ(At(image, camera, V(-0.27, 0.0, 0.0)), Shaded(kTable, kLitTable));
}

TEST(ShadowTest, APrimitiveThatDoesNotCastLeavesTheTableLit) {
  Drawing drawing = Table();
  drawing.primitives.push_back({Sphere{V(0.0, 0.0, 0.2), 0.05}, kRed, false});
  const Camera camera = Overhead();
  EXPECT_EQ(At(Render(drawing, camera).value(), camera, V(-0.2, 0.0, 0.0)), Shaded(kTable, kLitTable));
}

//! How many pixels along the row through the shadow's centre are neither fully lit nor fully
//! shadowed, for a ball `height` above the table.
int PenumbraPixels(double softness, double height) {
  Drawing drawing = Table(softness);
  drawing.primitives.push_back({Sphere{V(0.0, 0.0, height), 0.05}, kRed});
  const Camera camera = Overhead();
  const cv::Mat image = Render(drawing, camera).value();
  const auto uv = Project(camera, V(-height, 0.0, 0.0)).value();
  const int row = static_cast<int>(std::lround(uv.y()));
  const std::uint8_t dark = Shaded(kTable, kAmbient)[2], light = Shaded(kTable, kLitTable)[2];
  int between = 0;
  for (int col = 0; col < image.cols; ++col) {
    const std::uint8_t red = image.at<cv::Vec3b>(row, col)[2];
    if (red > dark && red < light) ++between;
  }
  EXPECT_EQ(image.at<cv::Vec3b>(row, static_cast<int>(std::lround(uv.x())))[2], dark) << "no umbra";
  return between;
}

TEST(ShadowTest, ASoftLightsPenumbraWidensWithTheCastersHeight) {
  const int hard = PenumbraPixels(0.0, 0.15);
  const int soft_low = PenumbraPixels(0.08, 0.1);
  const int soft_high = PenumbraPixels(0.08, 0.2);
  std::printf("penumbra pixels across the shadow: hard %d, soft at 10 cm %d, at 20 cm %d\n", hard, soft_low, soft_high);
  EXPECT_LE(hard, 4);  // an edge a texel wide on each side
  EXPECT_GE(soft_low, hard + 4);
  EXPECT_GE(soft_high, soft_low + 4);
}

TEST(ShadowTest, AFrameWithShadowsIsTheSameBitsOnAnyNumberOfThreads) {
  Drawing drawing = Table(0.05);
  for (int i = 0; i < 12; ++i) {
    const double x = -0.3 + 0.05 * i, y = 0.2 * std::sin(i);
    drawing.primitives.push_back({Sphere{V(x, y, 0.03 + 0.02 * (i % 3)), 0.03}, kRed});
    drawing.primitives.push_back({Box{Eigen::Isometry3d(Eigen::Translation3d(x, -y, 0.025)), V(0.05, 0.04, 0.05)}, kBlue});
  }
  const Camera camera = Overhead();
  Rendering one, three;
  ASSERT_TRUE(RenderImageInto(drawing, camera, one, 1).has_value());
  ASSERT_TRUE(RenderImageInto(drawing, camera, three, 3).has_value());
  EXPECT_EQ(cv::norm(one.image, three.image, cv::NORM_INF), 0.0);
  // And again into the same buffers: the reused map gives the same frame.
  const cv::Mat first = one.image.clone();
  ASSERT_TRUE(RenderImageInto(drawing, camera, one, 1).has_value());
  EXPECT_EQ(cv::norm(first, one.image, cv::NORM_INF), 0.0);
}

TEST(ShadowTest, ASoftnessOutOfRangeIsRefused) {
  Drawing drawing = Table(-0.1);
  EXPECT_FALSE(Render(drawing, Overhead()).has_value());
  drawing.light.softness = kMaxSoftness * 2.0;
  const auto refused = Render(drawing, Overhead());
  ASSERT_FALSE(refused.has_value());
  EXPECT_NE(refused.error().find("softness"), std::string::npos) << refused.error();
}

}  // namespace
}  // namespace simrip::render
