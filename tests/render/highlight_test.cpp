// SimRip tests — specular highlights and the light's colour: a white spot where a glossy surface
// mirrors the light into the eye, smaller for a shinier light, none on matte primitives, none
// in shadow; a tinted light scales every channel of what it lights; lights out of range refused.
#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "render/render.hpp"

namespace simrip::render {
namespace {

using V = Eigen::Vector3d;

const Rgb kTable{170, 140, 105};
const Rgb kBlue{40, 60, 200};

//! Straight down from 1 m on a glossy blue ball of 5 cm radius on the table, lit from the camera's
//! side, so the highlight sits on the ball's top.
Drawing GlossyBall(double specular, double shininess = 100.0, bool glossy = true) {
  Drawing drawing;
  drawing.primitives.push_back(MakeTable({1.2, 1.2, 0.05}, kTable));
  drawing.primitives.push_back({Sphere{V(0.0, 0.0, 0.05), 0.05}, kBlue, true, glossy});
  drawing.light.toward_light_W = V(0.0, 0.0, 1.0);
  drawing.light.specular = specular;
  drawing.light.shininess = shininess;
  return drawing;
}

Camera Overhead() { return Camera{IntrinsicsFromHorizontalFov(641, 481, 0.6), LookAt(V(0.001, 0.0, 1.0), V::Zero()).value()}; }

//! How many of the ball's pixels are brighter in red than its diffuse shading can make them:
//! blue's red channel is 40, so anything over 41 is the highlight's white.
int HighlightPixels(const cv::Mat& image) {
  int count = 0;
  for (int row = 0; row < image.rows; ++row) {
    for (int col = 0; col < image.cols; ++col) {
      const cv::Vec3b& bgr = image.at<cv::Vec3b>(row, col);
      count += bgr[0] > bgr[2] && bgr[2] > 41;  // blue dominates (the ball) and red is raised
    }
  }
  return count;
}

TEST(HighlightTest, AGlossyBallShowsAWhiteSpotWhereItMirrorsTheLightAndAShinierLightMakesItSmaller) {
  const Camera camera = Overhead();
  const cv::Mat broad = Render(GlossyBall(0.5, 20.0), camera).value();
  const cv::Mat tight = Render(GlossyBall(0.5, 400.0), camera).value();
  const int broad_spot = HighlightPixels(broad), tight_spot = HighlightPixels(tight);
  std::printf("highlight pixels: shininess 20 %d, shininess 400 %d\n", broad_spot, tight_spot);
  EXPECT_GT(tight_spot, 10);
  EXPECT_GT(broad_spot, 4 * tight_spot);
  // The spot's peak is at the top of the ball (the image centre), half white.
  const cv::Vec3b peak = tight.at<cv::Vec3b>(240, 320);
  EXPECT_NEAR(peak[2], 40 + 0.5 * 255, 2);
  EXPECT_EQ(peak[0], 255);
}

TEST(HighlightTest, NoHighlightWithoutSpecularOrOnAMatteSurface) {
  const Camera camera = Overhead();
  const cv::Mat none = Render(GlossyBall(0.0), camera).value();
  EXPECT_EQ(HighlightPixels(none), 0);
  const cv::Mat matte = Render(GlossyBall(0.5, 100.0, false), camera).value();
  EXPECT_EQ(cv::norm(none, matte, cv::NORM_INF), 0.0) << "a matte ball is drawn as without the light's specular";
  // The table is matte: it is never whiter than its colour lit straight on.
  const cv::Vec3b table = Render(GlossyBall(1.0, 1.0), camera).value().at<cv::Vec3b>(20, 20);
  EXPECT_EQ(table, cv::Vec3b(kTable[2], kTable[1], kTable[0]));
}

TEST(HighlightTest, AGlossyBallInShadowShowsNoHighlight) {
  Drawing drawing = GlossyBall(0.5);
  drawing.light.casts_shadows = true;
  drawing.light.toward_light_W = V(1.0, 0.0, 1.0);
  const Camera camera = Overhead();
  const int lit = HighlightPixels(Render(drawing, camera).value());
  // A slab high up between the ball and the light, out of the camera's view.
  drawing.primitives.push_back({Box{Eigen::Isometry3d(Eigen::Translation3d(0.3, 0.0, 0.35)), V(0.2, 0.2, 0.01)}, kTable});
  const int shadowed = HighlightPixels(Render(drawing, camera).value());
  EXPECT_GT(lit, 10);
  EXPECT_EQ(shadowed, 0);
}

TEST(HighlightTest, ATintedLightScalesEachChannelOfEverythingItLights) {
  const Camera camera = Overhead();
  Drawing white = GlossyBall(0.5, 100.0);
  Drawing warm = white;
  warm.light.tint = {1.0, 0.8, 0.5};
  const cv::Mat a = Render(white, camera).value(), b = Render(warm, camera).value();
  for (const cv::Point at : {cv::Point(20, 20), cv::Point(330, 250), cv::Point(320, 240)}) {
    const cv::Vec3b w = a.at<cv::Vec3b>(at), t = b.at<cv::Vec3b>(at);
    EXPECT_NEAR(t[2], w[2], 1) << at;          // red at 1
    EXPECT_NEAR(t[1], 0.8 * w[1], 1.5) << at;  // green at 0.8
    if (w[0] < 255) EXPECT_NEAR(t[0], 0.5 * w[0], 1.5) << at;  // blue at 0.5, where not saturated
  }
  warm.light.tint = {1.0, 1.1, 1.0};
  EXPECT_FALSE(Render(warm, camera).has_value());
}

TEST(HighlightTest, ALightsSpecularOrShininessOutOfRangeIsRefused) {
  for (const auto& [specular, shininess] : {std::pair{-0.1, 100.0}, {1.5, 100.0}, {0.5, 0.5}, {0.5, 2e4}, {0.5, NAN}}) {
    const auto refused = Render(GlossyBall(specular, shininess), Overhead());
    ASSERT_FALSE(refused.has_value()) << specular << " " << shininess;
    EXPECT_NE(refused.error().find(specular < 0.0 || specular > 1.0 ? "specular" : "shininess"), std::string::npos)
        << refused.error();
  }
}

}  // namespace
}  // namespace simrip
