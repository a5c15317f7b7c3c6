#include "render/check.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace simrip::render {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

Camera GoodCamera() { return Camera{IntrinsicsFromHorizontalFov(320, 240, 1.0), Eigen::Isometry3d::Identity()}; }

std::string CameraError(const Camera& camera) {
  const auto checked = CheckCamera(camera);
  return checked ? "" : checked.error();
}

std::string DrawingError(const Primitive& primitive) {
  Drawing drawing;
  drawing.primitives = {MakeTable({1, 1, 0.1}, {}), MakeTable({1, 1, 0.1}, {}), primitive};
  const auto checked = CheckDrawing(drawing);
  return checked ? "" : checked.error();
}

TEST(CheckCameraTest, AcceptsOrdinaryAndLimitSizes) {
  EXPECT_EQ(CameraError(GoodCamera()), "");
  Camera camera = GoodCamera();
  camera.intrinsics.width = camera.intrinsics.height = 1;
  EXPECT_EQ(CameraError(camera), "");
  camera.intrinsics.width = camera.intrinsics.height = 4096;  // exactly kMaxImagePixels
  EXPECT_EQ(CameraError(camera), "");
}

TEST(CheckCameraTest, RefusesEmptyNegativeAndHugeImages) {
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{
           {0, 0}, {0, 240}, {320, 0}, {-5, 240}, {8193, 10}, {100000, 100000}, {5000, 5000}}) {
    Camera camera = GoodCamera();
    camera.intrinsics.width = w;
    camera.intrinsics.height = h;
    const std::string error = CameraError(camera);
    EXPECT_NE(error.find("image size " + std::to_string(w) + "x" + std::to_string(h)), std::string::npos) << error;
  }
}

TEST(CheckCameraTest, RefusesBadFocalLengthsAndPrincipalPoints) {
  for (double f : {0.0, -100.0, kNaN, kInf}) {
    Camera camera = GoodCamera();
    camera.intrinsics.fy = f;
    EXPECT_NE(CameraError(camera).find("focal"), std::string::npos) << f;
  }
  Camera camera = GoodCamera();
  camera.intrinsics.cx = kNaN;
  EXPECT_NE(CameraError(camera).find("principal"), std::string::npos);
}

TEST(CheckCameraTest, RefusesPosesThatAreNotRigid) {
  Camera scaled = GoodCamera();
  scaled.X_WC.linear() *= 2.0;
  Camera mirrored = GoodCamera();
  mirrored.X_WC.linear().col(0) *= -1.0;
  Camera nan = GoodCamera();
  nan.X_WC.translation().x() = kNaN;
  Camera far = GoodCamera();
  far.X_WC.translation().x() = 2.0 * kMaxExtent;
  for (const Camera& camera : {scaled, mirrored, nan, far}) {
    EXPECT_NE(CameraError(camera).find("X_WC"), std::string::npos);
  }
}

TEST(CheckDrawingTest, AcceptsZeroSizesAndNamesTheBadPrimitive) {
  EXPECT_EQ(DrawingError({Sphere{{0, 0, 0}, 0.0}, {}}), "");
  EXPECT_EQ(DrawingError({Box{Eigen::Isometry3d::Identity(), {0, 0, 0}}, {}}), "");
  EXPECT_EQ(DrawingError({Cylinder{Eigen::Isometry3d::Identity(), 0.0, 0.0}, {}}), "");
  EXPECT_EQ(DrawingError({Sphere{{0, 0, 0}, -1.0}, {}}).rfind("primitive 2: sphere radius -1", 0), 0u);
}

TEST(CheckDrawingTest, RefusesNonFiniteNegativeAndHugeShapes) {
  for (double bad : {-0.1, kNaN, kInf, 1e300}) {
    EXPECT_NE(DrawingError({Sphere{{0, 0, 0}, bad}, {}}), "") << bad;
    EXPECT_NE(DrawingError({Box{Eigen::Isometry3d::Identity(), {0.1, bad, 0.1}}, {}}), "") << bad;
    EXPECT_NE(DrawingError({Cylinder{Eigen::Isometry3d::Identity(), 0.1, bad}, {}}), "") << bad;
    EXPECT_NE(DrawingError({Cylinder{Eigen::Isometry3d::Identity(), bad, 0.1}, {}}), "") << bad;
  }
  for (double bad : {kNaN, -kInf, 2.0 * kMaxExtent}) {
    EXPECT_NE(DrawingError({Sphere{{0, bad, 0}, 0.1}, {}}).find("centre"), std::string::npos) << bad;
    Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
    X_WP.translation().z() = bad;
    EXPECT_NE(DrawingError({Box{X_WP, {0.1, 0.1, 0.1}}, {}}).find("pose"), std::string::npos) << bad;
  }
  Eigen::Isometry3d sheared = Eigen::Isometry3d::Identity();
  sheared.linear()(0, 1) = 0.5;
  EXPECT_NE(DrawingError({Box{sheared, {0.1, 0.1, 0.1}}, {}}).find("rigid"), std::string::npos);
  EXPECT_NE(DrawingError({Cylinder{sheared, 0.1, 0.1}, {}}).find("rigid"), std::string::npos);
}

TEST(CheckDrawingTest, RefusesBadLightAndFloor) {
  Drawing drawing;
  drawing.light.toward_light_W = Eigen::Vector3d::Zero();
  EXPECT_FALSE(CheckDrawing(drawing));
  drawing.light.toward_light_W = Eigen::Vector3d(0, kNaN, 1);
  EXPECT_FALSE(CheckDrawing(drawing));
  drawing.light.toward_light_W = Eigen::Vector3d(0, 0, 5);
  EXPECT_TRUE(CheckDrawing(drawing));
  for (double ambient : {-0.01, 1.01, kNaN}) {
    drawing.light.ambient = ambient;
    EXPECT_FALSE(CheckDrawing(drawing)) << ambient;
  }
  drawing.light.ambient = 1.0;
  EXPECT_TRUE(CheckDrawing(drawing));
  drawing.floor = Floor{kNaN, {}};
  EXPECT_FALSE(CheckDrawing(drawing));
}

}  // namespace
}  // namespace simrip::render
