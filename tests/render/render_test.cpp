#include "render/render.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "render/intersect.hpp"

namespace simrip::render {
namespace {

using V = Eigen::Vector3d;

// Odd sizes put the principal point on a pixel centre (160, 120), so symmetric shapes span
// whole pixels about it.
constexpr int kWidth = 321, kHeight = 241;
const double kHfov = M_PI / 3.0;

Camera Looking(const V& eye, const V& target) {
  return Camera{IntrinsicsFromHorizontalFov(kWidth, kHeight, kHfov), LookAt(eye, target).value()};
}

double Focal() { return IntrinsicsFromHorizontalFov(kWidth, kHeight, kHfov).fx; }

Rendering Draw(const Drawing& drawing, const Camera& camera) { return RenderWithIds(drawing, camera).value(); }

Primitive Ball(const V& center, double radius, Rgb color = {200, 30, 30}) { return {Sphere{center, radius}, color}; }

Primitive Block(const V& center, const V& size, Rgb color = {30, 30, 200}, double yaw = 0.0) {
  Box box;
  box.X_WP.translation() = center;
  box.X_WP.linear() = Eigen::AngleAxisd(yaw, V::UnitZ()).toRotationMatrix();
  box.size = size;
  return {box, color};
}

Primitive Tube(const Eigen::Isometry3d& X_WP, double radius, double length) {
  return {Cylinder{X_WP, radius, length}, {30, 200, 30}};
}

cv::Vec3b Bgr(Rgb rgb, double intensity = 1.0) {
  const auto channel = [intensity](std::uint8_t c) { return static_cast<std::uint8_t>(std::lround(c * intensity)); };
  return {channel(rgb[2]), channel(rgb[1]), channel(rgb[0])};
}

std::int32_t IdAt(const Rendering& r, int row, int col) { return r.ids.at<std::int32_t>(row, col); }

struct Region {
  int count = 0;
  int col0 = INT_MAX, col1 = -1, row0 = INT_MAX, row1 = -1;
  double mean_u = 0.0, mean_v = 0.0;
};

Region RegionOf(const Rendering& r, std::int32_t id) {
  Region region;
  for (int row = 0; row < r.ids.rows; ++row) {
    for (int col = 0; col < r.ids.cols; ++col) {
      if (IdAt(r, row, col) != id) continue;
      ++region.count;
      region.col0 = std::min(region.col0, col);
      region.col1 = std::max(region.col1, col);
      region.row0 = std::min(region.row0, row);
      region.row1 = std::max(region.row1, row);
      region.mean_u += col;
      region.mean_v += row;
    }
  }
  if (region.count > 0) {
    region.mean_u /= region.count;
    region.mean_v /= region.count;
  }
  return region;
}

int CountInRow(const Rendering& r, int row, std::int32_t id) {
  int n = 0;
  for (int col = 0; col < r.ids.cols; ++col) n += IdAt(r, row, col) == id;
  return n;
}

int CountInColumn(const Rendering& r, int col, std::int32_t id) {
  int n = 0;
  for (int row = 0; row < r.ids.rows; ++row) n += IdAt(r, row, col) == id;
  return n;
}

//! How many pixel centres (at integers) lie within +-half of integer centre c.
int Span(double half) { return 2 * static_cast<int>(std::floor(half)) + 1; }

TEST(RenderTest, SphereStraightAheadIsThePinholeCircle) {
  Drawing drawing;
  drawing.primitives = {Ball({0, 0, 0.3}, 0.2)};
  const Rendering r = Draw(drawing, Looking({-2, 0, 0.3}, {0, 0, 0.3}));
  // The silhouette is the cone tangent to the sphere: radius f * tan(asin(r / d)).
  const double radius_px = Focal() * 0.2 / std::sqrt(2.0 * 2.0 - 0.2 * 0.2);
  const Region region = RegionOf(r, 0);
  EXPECT_NEAR(region.mean_u, 160.0, 0.5);
  EXPECT_NEAR(region.mean_v, 120.0, 0.5);
  EXPECT_NEAR(std::sqrt(region.count / M_PI), radius_px, 1.0);
  EXPECT_NEAR(CountInRow(r, 120, 0), 2.0 * radius_px, 1.0);
  EXPECT_NEAR(CountInColumn(r, 160, 0), 2.0 * radius_px, 1.0);
}

TEST(RenderTest, OffAxisSphereLandsWhereProjectPutsItsCentre) {
  Drawing drawing;
  drawing.primitives = {Ball({0.1, 0.35, 0.5}, 0.04)};
  const Camera camera = Looking({-1.5, -0.2, 0.1}, {0, 0, 0});
  const Region region = RegionOf(Draw(drawing, camera), 0);
  const Eigen::Vector2d uv = Project(camera, {0.1, 0.35, 0.5}).value();
  ASSERT_GT(region.count, 50);
  EXPECT_NEAR(region.mean_u, uv.x(), 1.0);
  EXPECT_NEAR(region.mean_v, uv.y(), 1.0);
}

TEST(RenderTest, NearerHidesFartherWhateverTheirOrder) {
  const Camera camera = Looking({-2, 0, 0}, {0, 0, 0});
  const Primitive near = Ball({-0.5, 0, 0}, 0.1, {220, 0, 0});
  const Primitive far = Block({0.5, 0, 0}, {0.6, 0.6, 0.6}, {0, 0, 220});
  Drawing near_first, far_first;
  near_first.primitives = {near, far};
  far_first.primitives = {far, near};
  const Rendering a = Draw(near_first, camera), b = Draw(far_first, camera);
  EXPECT_EQ(IdAt(a, 120, 160), 0);
  EXPECT_EQ(IdAt(b, 120, 160), 1);
  EXPECT_EQ(a.image.at<cv::Vec3b>(120, 160), b.image.at<cv::Vec3b>(120, 160));
  EXPECT_GT(a.image.at<cv::Vec3b>(120, 160)[2], 0);  // red (BGR's last channel), not blue
  EXPECT_EQ(a.image.at<cv::Vec3b>(120, 160)[0], 0);
  // Beside the ball (18.5 px in radius), the box (38 px half-width).
  EXPECT_EQ(IdAt(a, 120, 160 + 30), 1);
  EXPECT_GT(a.image.at<cv::Vec3b>(120, 160 + 30)[0], 0);
  EXPECT_EQ(a.image.at<cv::Vec3b>(120, 160 + 30)[2], 0);
  // Same picture either way round: the ids swap, nothing else changes.
  cv::Mat swapped = 1 - b.ids;
  swapped.setTo(kNoPrimitive, b.ids == kNoPrimitive);
  EXPECT_EQ(cv::countNonZero(a.ids != swapped), 0);
  EXPECT_EQ(cv::norm(a.image, b.image, cv::NORM_INF), 0.0);
}

TEST(RenderTest, DepthIsResolvedPerPixelNotPerObject) {
  // A ball sunk to its equator in the table, seen from just above the table top: its upper
  // half shows, the table top hides its lower half, inside one silhouette.
  const Camera camera = Looking({-1.5, 0, 0.1}, {0, 0, 0});
  const Eigen::Vector2d upper = Project(camera, {-0.0866, 0, 0.05}).value();
  const Eigen::Vector2d lower = Project(camera, {-0.0866, 0, -0.05}).value();
  for (bool table_first : {true, false}) {
    Drawing drawing;
    drawing.primitives = {MakeTable({0.9, 1.2, 0.05}, {180, 150, 110}), Ball({0, 0, 0}, 0.1)};
    if (!table_first) std::swap(drawing.primitives[0], drawing.primitives[1]);
    const std::int32_t table = table_first ? 0 : 1, ball = 1 - table;
    const Rendering r = Draw(drawing, camera);
    EXPECT_EQ(IdAt(r, std::lround(upper.y()), std::lround(upper.x())), ball);
    EXPECT_EQ(IdAt(r, std::lround(lower.y()), std::lround(lower.x())), table);
  }
}

TEST(RenderTest, BoxFaceOnSpansItsNearFacesProjection) {
  const Camera camera = Looking({-2, 0, 0}, {0, 0, 0});
  // The near face at x = -0.1 is 1.9 m away; the side faces point away from the eye.
  const int cols = Span(Focal() * 0.2 / 1.9), rows = Span(Focal() * 0.15 / 1.9);
  for (const Primitive& box : {Block({0, 0, 0}, {0.2, 0.4, 0.3}), Block({0, 0, 0}, {0.4, 0.2, 0.3}, {}, M_PI / 2)}) {
    Drawing drawing;
    drawing.primitives = {box};
    const Region region = RegionOf(Draw(drawing, camera), 0);
    EXPECT_EQ(region.col1 - region.col0 + 1, cols);
    EXPECT_EQ(region.row1 - region.row0 + 1, rows);
    EXPECT_EQ(region.col0 + region.col1, 2 * 160);
    EXPECT_EQ(region.row0 + region.row1, 2 * 120);
    EXPECT_EQ(region.count, cols * rows);  // a filled rectangle
  }
}

TEST(RenderTest, CylinderSideOnIsARoundedTubeAndEndOnADisc) {
  const Camera camera = Looking({-2, 0, 0}, {0, 0, 0});
  Drawing side;
  side.primitives = {Tube(Eigen::Isometry3d::Identity(), 0.1, 0.4)};
  const Rendering s = Draw(side, camera);
  // Across: tangent lines to the tube at 2 m, narrower than a 0.2 m box's near face (29 px).
  const int across = Span(Focal() * 0.1 / std::sqrt(2.0 * 2.0 - 0.1 * 0.1));
  EXPECT_EQ(CountInRow(s, 120, 0), across);
  EXPECT_LT(across, Span(Focal() * 0.1 / 1.9));
  // Up the middle: the near rim of each cap at 1.9 m; the caps themselves face away.
  EXPECT_EQ(CountInColumn(s, 160, 0), Span(Focal() * 0.2 / 1.9));

  Eigen::Isometry3d along_gaze = Eigen::Isometry3d::Identity();
  along_gaze.linear() = Eigen::AngleAxisd(M_PI / 2, V::UnitY()).toRotationMatrix();  // axis along +x
  Drawing end;
  end.primitives = {Tube(along_gaze, 0.1, 0.4)};
  const Rendering e = Draw(end, camera);
  const double disc_px = Focal() * 0.1 / 1.8;  // the near cap at 1.8 m
  EXPECT_NEAR(std::sqrt(RegionOf(e, 0).count / M_PI), disc_px, 1.0);
  EXPECT_EQ(IdAt(e, 120 + 10, 160 + 10), 0);             // 14.1 px out: inside the 15.4 px disc
  EXPECT_EQ(IdAt(e, 120 + 12, 160 + 12), kNoPrimitive);  // 17.0 px out: a square would have it
}

TEST(RenderTest, ShadingIsLambertPlusAmbient) {
  const Camera camera = Looking({-2, 0, 0}, {0, 0, 0});
  Drawing drawing;
  const Rgb color{200, 100, 50};
  drawing.primitives = {Block({0, 0, 0}, {0.2, 0.4, 0.3}, color)};
  drawing.light.ambient = 0.2;
  const auto face = [&](const V& toward_light) {
    drawing.light.toward_light_W = toward_light;
    return Render(drawing, camera).value().at<cv::Vec3b>(120, 160);
  };
  // The face's normal is -x, toward the eye.
  EXPECT_EQ(face({-1, 0, 0}), Bgr(color));
  EXPECT_EQ(face({-5, 0, 0}), Bgr(color));                                      // length does not matter
  EXPECT_EQ(face({-0.5, 0, std::sqrt(3.0) / 2}), Bgr(color, 0.2 + 0.8 * 0.5));  // 60 degrees off
  EXPECT_EQ(face({1, 0, 0}), Bgr(color, 0.2));                                  // lit from behind
}

TEST(RenderTest, SurfaceFacingTheLightIsBrighterThanOneAtGrazing) {
  Drawing drawing;
  const Rgb color{100, 200, 150};
  drawing.primitives = {Ball({0, 0, 0}, 0.3, color)};
  drawing.light = Light{V::UnitZ(), 0.25};
  const Rendering r = Draw(drawing, Looking({-2, 0, 0}, {0, 0, 0}));
  const double radius_px = Focal() * 0.3 / std::sqrt(4.0 - 0.09);
  const cv::Vec3b centre = r.image.at<cv::Vec3b>(120, 160);  // normal toward the eye: 90 deg to the light
  const cv::Vec3b top = r.image.at<cv::Vec3b>(120 - static_cast<int>(0.8 * radius_px), 160);
  EXPECT_EQ(centre, Bgr(color, 0.25));
  EXPECT_GT(top[1], centre[1] + 80);
  EXPECT_LE(top[1], 200);
}

TEST(RenderTest, BackgroundShowsWhereNothingIs) {
  Drawing drawing;
  drawing.background = {1, 2, 3};
  drawing.primitives = {Ball({0, 0, 0}, 0.1, {250, 250, 250})};
  const Rendering r = Draw(drawing, Looking({-2, 0.3, 0.4}, {0, 0, 0}));
  const int background = cv::countNonZero(r.ids == kNoPrimitive);
  EXPECT_EQ(background + cv::countNonZero(r.ids == 0), kWidth * kHeight);
  EXPECT_GT(background, kWidth * kHeight / 2);
  cv::Mat is_background_colour;
  cv::inRange(r.image, cv::Scalar(3, 2, 1), cv::Scalar(3, 2, 1), is_background_colour);
  EXPECT_EQ(cv::countNonZero(is_background_colour != (r.ids == kNoPrimitive)), 0);
}

TEST(RenderTest, FloorFillsBelowTheHorizonOnlyFromAbove) {
  Drawing drawing;
  drawing.floor = Floor{-0.75, {90, 80, 70}};
  drawing.light.toward_light_W = V::UnitZ();
  const Rendering r = Draw(drawing, Looking({0, 0, -0.25}, {1, 0, -0.25}));
  for (int row : {0, 60, 119}) EXPECT_EQ(CountInRow(r, row, kNoPrimitive), kWidth) << row;
  for (int row : {121, 180, 240}) EXPECT_EQ(CountInRow(r, row, kFloorId), kWidth) << row;
  EXPECT_EQ(r.image.at<cv::Vec3b>(200, 10), Bgr({90, 80, 70}));
  const Rendering below = Draw(drawing, Looking({0, 0, -1.0}, {1, 0, -2.0}));
  EXPECT_EQ(cv::countNonZero(below.ids == kFloorId), 0);
}

TEST(RenderTest, LookAtTargetRendersAtTheImageCentre) {
  Drawing drawing;
  drawing.primitives = {Ball({0.1, 0.2, 0.05}, 0.03)};
  const Region region = RegionOf(Draw(drawing, Looking({0.9, -0.5, 0.6}, {0.1, 0.2, 0.05})), 0);
  ASSERT_GT(region.count, 100);
  EXPECT_NEAR(region.mean_u, 160.0, 0.5);
  EXPECT_NEAR(region.mean_v, 120.0, 0.5);
}

TEST(RenderTest, ObjectsBehindTheCameraAreNotDrawn) {
  Drawing drawing;
  drawing.primitives = {Ball({-1, 0, 0}, 0.3), Block({-2, 0, 0}, {1, 1, 1}),
                      Tube(Eigen::Isometry3d::Identity(), 0.2, 0.2)};
  std::get<Cylinder>(drawing.primitives[2].shape).X_WP.translation() = V(-0.5, 0.2, 0);
  const Rendering r = Draw(drawing, Looking({0, 0, 0}, {1, 0, 0}));
  EXPECT_EQ(cv::countNonZero(r.ids != kNoPrimitive), 0);
}

TEST(RenderTest, ACameraInsideABoxSeesOutOfIt) {
  // The robot's camera sits inside its own head box.
  Drawing drawing;
  drawing.primitives = {Block({0.6, 0, 0.5}, {0.1, 0.14, 0.08}), Ball({1.5, 0, 0.5}, 0.1)};
  const Rendering r = Draw(drawing, Looking({0.6, 0, 0.5}, {1.5, 0, 0.5}));
  EXPECT_EQ(cv::countNonZero(r.ids == 0), 0);
  EXPECT_EQ(IdAt(r, 120, 160), 1);
}

TEST(RenderTest, ZeroSizedShapesAreNeverSeen) {
  Drawing drawing;
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  X_WP.translation() = V(0, 0.2, 0);
  drawing.primitives = {Ball({0, 0, 0}, 0.0), Block({0, -0.2, 0}, {0.2, 0.0, 0.2}), Tube(X_WP, 0.1, 0.0)};
  const Rendering r = Draw(drawing, Looking({-2, 0, 0}, {0, 0, 0}));  // the ball's centre is on a pixel ray
  EXPECT_EQ(cv::countNonZero(r.ids != kNoPrimitive), 0);
}

TEST(RenderTest, EmptyDrawingIsAllBackgroundInOpenCvsLayout) {
  Drawing drawing;
  drawing.background = {10, 20, 30};
  const Rendering r = Draw(drawing, Looking({0, 0, 1}, {0, 0, 0}));
  EXPECT_EQ(r.image.type(), CV_8UC3);
  EXPECT_EQ(r.ids.type(), CV_32SC1);
  EXPECT_EQ(r.image.size(), cv::Size(kWidth, kHeight));
  EXPECT_EQ(r.ids.size(), cv::Size(kWidth, kHeight));
  EXPECT_EQ(cv::countNonZero(r.ids != kNoPrimitive), 0);
  cv::Mat diff;
  cv::absdiff(r.image, cv::Scalar(30, 20, 10), diff);  // BGR
  EXPECT_EQ(cv::norm(diff, cv::NORM_INF), 0.0);
}

TEST(RenderTest, DepthImageHoldsTheDepthOfWhatEachPixelShows) {
  Drawing drawing;
  drawing.primitives = {Block({0, 0, 0}, {0.2, 0.4, 0.3})};
  const Rendering r = Draw(drawing, Looking({-2, 0, 0}, {0, 0, 0}));
  EXPECT_EQ(r.depth.type(), CV_64FC1);
  EXPECT_NEAR(r.depth.at<double>(120, 160), 1.9, 1e-12);
  EXPECT_NEAR(r.depth.at<double>(120 + 10, 160 + 20), 1.9, 1e-12);  // depth along the axis, not range
  EXPECT_TRUE(std::isinf(r.depth.at<double>(0, 0)));
}

TEST(RenderTest, RenderIntoReusesItsBuffersAndKeepsThemOnError) {
  Drawing drawing;
  drawing.primitives = {Ball({0, 0, 0}, 0.2)};
  const Camera camera = Looking({-2, 0, 0}, {0, 0, 0});
  Rendering frame;
  ASSERT_TRUE(RenderInto(drawing, camera, frame));
  const uchar* pixels = frame.image.data;
  std::get<Sphere>(drawing.primitives[0].shape).p_WP = V(0, 0.3, 0);
  ASSERT_TRUE(RenderInto(drawing, camera, frame));
  EXPECT_EQ(frame.image.data, pixels);
  const Rendering fresh = Draw(drawing, camera);
  EXPECT_EQ(cv::norm(frame.image, fresh.image, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::countNonZero(frame.ids != fresh.ids), 0);
  EXPECT_NE(IdAt(frame, 120, 160), 0);  // the moved ball no longer covers the centre

  Camera broken = camera;
  broken.intrinsics.fx = 0.0;
  EXPECT_FALSE(RenderInto(drawing, broken, frame));
  EXPECT_EQ(cv::norm(frame.image, fresh.image, cv::NORM_INF), 0.0);
}

TEST(RenderTest, HostileInputsGiveAnErrorAndNoImage) {
  Drawing drawing;
  drawing.primitives = {Ball({0, 0, 0}, 0.1)};
  Camera camera = Looking({-2, 0, 0}, {0, 0, 0});
  camera.intrinsics.width = camera.intrinsics.height = 0;
  const auto empty = RenderWithIds(drawing, camera);
  ASSERT_FALSE(empty);
  EXPECT_NE(empty.error().find("0x0"), std::string::npos);
  camera.intrinsics.width = camera.intrinsics.height = 100000;
  EXPECT_FALSE(Render(drawing, camera));
  camera.intrinsics.width = camera.intrinsics.height = 1;
  camera.intrinsics.cx = camera.intrinsics.cy = 0.0;
  const auto one = RenderWithIds(drawing, camera);
  ASSERT_TRUE(one);
  EXPECT_EQ(IdAt(*one, 0, 0), 0);
  drawing.primitives.push_back(Ball({0, 0, 0}, std::nan("")));
  const auto bad = Render(drawing, camera);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().find("primitive 1"), std::string::npos);
}

// The reference: every primitive's ray test on every pixel, no screen rectangles, in W.
struct Reference {
  std::int32_t id = kNoPrimitive;
  double t = std::numeric_limits<double>::infinity();
  double runner_up = std::numeric_limits<double>::infinity();
  V normal_W = V::Zero();
};

Reference CastThroughEverything(const Drawing& drawing, const Camera& camera, int row, int col) {
  const V eye = camera.X_WC.translation();
  const V d_W = camera.X_WC.linear() * PixelRay(camera.intrinsics, col, row);
  Reference best;
  const auto consider = [&best](std::int32_t id, double t, const V& normal_W) {
    if (t < best.t) {
      best.runner_up = best.t;
      best = Reference{id, t, best.runner_up, normal_W};
    } else {
      best.runner_up = std::min(best.runner_up, t);
    }
  };
  for (std::size_t i = 0; i < drawing.primitives.size(); ++i) {
    const auto id = static_cast<std::int32_t>(i);
    const auto& shape = drawing.primitives[i].shape;
    std::optional<Hit> hit;
    Eigen::Matrix3d R_WP = Eigen::Matrix3d::Identity();
    if (const auto* s = std::get_if<Sphere>(&shape)) {
      hit = IntersectSphere({eye, d_W}, s->p_WP, s->radius, kNearDepth);
    } else if (const auto* b = std::get_if<Box>(&shape)) {
      R_WP = b->X_WP.linear();
      hit = IntersectBox({b->X_WP.inverse() * eye, R_WP.transpose() * d_W}, b->size / 2, kNearDepth);
    } else if (const auto* c = std::get_if<Cylinder>(&shape)) {
      R_WP = c->X_WP.linear();
      hit = IntersectCylinder({c->X_WP.inverse() * eye, R_WP.transpose() * d_W}, c->radius, c->length / 2, kNearDepth);
    }
    if (hit) consider(id, hit->t, R_WP * hit->normal);
  }
  if (drawing.floor && eye.z() > drawing.floor->z && d_W.z() < 0.0) {
    const double t = (drawing.floor->z - eye.z()) / d_W.z();
    if (t > kNearDepth) consider(kFloorId, t, V::UnitZ());
  }
  return best;
}

TEST(RenderTest, MatchesRayCastingEveryPrimitiveOnEveryPixel) {
  // Random rotated shapes around a random eye, some behind it and some cut by the near plane:
  // the screen rectangles must not lose a single pixel.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0), size(0.05, 0.6);
  const auto rotation = [&] {
    return Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  };
  int compared = 0, covered = 0, behind = 0, cut = 0;
  for (int trial = 0; trial < 30; ++trial) {
    Drawing drawing;
    drawing.floor = Floor{-1.2, {90, 90, 90}};
    drawing.light = Light{V(u(rng), u(rng), 1.0), 0.3};
    std::vector<V> centers_W;
    for (int i = 0; i < 12; ++i) {
      Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
      X_WP.linear() = rotation();
      X_WP.translation() = V(u(rng), u(rng), u(rng));
      centers_W.push_back(X_WP.translation());
      const Rgb color{static_cast<std::uint8_t>(40 + 17 * i), static_cast<std::uint8_t>(200 - 11 * i), 120};
      switch (i % 3) {
        case 0:
          drawing.primitives.push_back({Sphere{X_WP.translation(), size(rng) / 2}, color});
          break;
        case 1:
          drawing.primitives.push_back({Box{X_WP, V(size(rng), size(rng), size(rng))}, color});
          break;
        default:
          drawing.primitives.push_back({Cylinder{X_WP, size(rng) / 2, size(rng)}, color});
          break;
      }
    }
    Camera camera{IntrinsicsFromHorizontalFov(64, 48, 1.3),
                  LookAt(V(u(rng), u(rng), u(rng)), V(u(rng), u(rng), u(rng))).value()};
    for (const V& center_W : centers_W) {
      const double z_C = (camera.X_WC.inverse() * center_W).z();
      behind += z_C < 0.0;
      cut += std::abs(z_C) < 0.025;  // every shape reaches at least 0.025 m from its centre
    }
    const Rendering r = Draw(drawing, camera);
    for (int row = 0; row < 48; ++row) {
      for (int col = 0; col < 64; ++col) {
        const Reference ref = CastThroughEverything(drawing, camera, row, col);
        if (ref.runner_up - ref.t < 1e-9 * ref.t) continue;  // a tie either answer may win
        ++compared;
        covered += ref.id >= 0;
        ASSERT_EQ(IdAt(r, row, col), ref.id) << "trial " << trial << " pixel " << col << "," << row;
        if (ref.id == kNoPrimitive) continue;
        const Rgb rgb = ref.id == kFloorId ? drawing.floor->color : drawing.primitives[ref.id].color;
        const double lambert = std::max(0.0, ref.normal_W.dot(drawing.light.toward_light_W.normalized()));
        const cv::Vec3b expected = Bgr(rgb, 0.3 + 0.7 * lambert), got = r.image.at<cv::Vec3b>(row, col);
        for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(got[ch], expected[ch], 1) << "trial " << trial;
      }
    }
  }
  EXPECT_GT(compared, 30 * 64 * 48 * 99 / 100);
  EXPECT_GT(covered, compared / 5);
  EXPECT_GT(behind, 30);
  EXPECT_GT(cut, 3);
}

TEST(RenderTest, RenderImageIntoIsRenderIntoWithoutIds) {
  // The camera's path draws the same image and depth to the bit, and no id image, on any
  // number of threads.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0), size(0.05, 0.6);
  for (int trial = 0; trial < 20; ++trial) {
    Drawing drawing;
    drawing.floor = Floor{-1.2, {90, 90, 90}};
    drawing.primitives.push_back(MakeTable({0.9, 1.2, 0.05}, {170, 140, 105}));
    for (int i = 0; i < 12; ++i) {
      Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
      X_WP.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
      X_WP.translation() = V(u(rng), u(rng), u(rng));
      const Rgb color{static_cast<std::uint8_t>(40 + 17 * i), 100, 120};
      if (i % 3 == 0) drawing.primitives.push_back({Sphere{X_WP.translation(), size(rng) / 2}, color});
      if (i % 3 == 1) drawing.primitives.push_back({Box{X_WP, V(size(rng), size(rng), size(rng))}, color});
      if (i % 3 == 2) drawing.primitives.push_back({Cylinder{X_WP, size(rng) / 2, size(rng)}, color});
    }
    const Camera camera{IntrinsicsFromHorizontalFov(160, 120, 1.2),
                        LookAt(V(1.5 * u(rng), 1.5 * u(rng), 1.0 + u(rng)), V(0.2 * u(rng), 0.2 * u(rng), 0.0)).value()};
    const Rendering full = Draw(drawing, camera);
    Rendering image_only;
    image_only.ids = cv::Mat(3, 3, CV_32SC1, cv::Scalar(7));
    ASSERT_TRUE(RenderImageInto(drawing, camera, image_only).has_value());
    EXPECT_TRUE(image_only.ids.empty());
    EXPECT_EQ(cv::norm(full.image, image_only.image, cv::NORM_INF), 0.0) << "trial " << trial;
    ASSERT_EQ(full.depth.size(), image_only.depth.size());
    EXPECT_EQ(std::memcmp(full.depth.data, image_only.depth.data, full.depth.total() * sizeof(double)), 0);
    for (const int threads : {2, 3}) {  // interleaved rows drawn by more threads: the same bits
      Rendering shared;
      ASSERT_TRUE(RenderImageInto(drawing, camera, shared, threads).has_value());
      EXPECT_EQ(cv::norm(full.image, shared.image, cv::NORM_INF), 0.0) << "trial " << trial << ", " << threads;
      EXPECT_EQ(std::memcmp(full.depth.data, shared.depth.data, full.depth.total() * sizeof(double)), 0);
    }
  }
}

TEST(RenderTest, BoxDepthIsIntersectBoxsEnteringTime) {
  // The box path tries only the faces turned to the eye, yet finds IntersectBox's very t.
  Drawing drawing;
  Box box;
  box.X_WP.linear() = Eigen::AngleAxisd(0.4, V(0.3, 0.2, 1.0).normalized()).toRotationMatrix();
  box.size = V(0.9, 1.2, 0.05);
  drawing.primitives.push_back({box, {170, 140, 105}});
  const Camera camera = Looking(V(0.9, 0.5, 0.7), V(0.0, 0.0, 0.0));
  const Rendering r = Draw(drawing, camera);
  // The renderer's rays, built as it builds them, so the two agree to the bit.
  const Eigen::Isometry3d X_CP = camera.X_WC.inverse(Eigen::Isometry) * box.X_WP;
  const Eigen::Matrix3d R_PC = X_CP.linear().transpose();
  const V eye_P = -(R_PC * X_CP.translation());
  const Intrinsics& k = camera.intrinsics;
  int hits = 0;
  for (int row = 0; row < kHeight; ++row) {
    const V row_dir = R_PC.col(1) * ((row - k.cy) / k.fy) + R_PC.col(2);
    for (int col = 0; col < kWidth; ++col) {
      const Ray ray{eye_P, R_PC.col(0) * ((col - k.cx) / k.fx) + row_dir};
      const auto hit = IntersectBox(ray, box.size / 2.0, kNearDepth);
      if (!hit || IdAt(r, row, col) != 0) continue;
      ++hits;
      ASSERT_EQ(r.depth.at<double>(row, col), hit->t) << col << "," << row;
    }
  }
  EXPECT_GT(hits, kWidth * kHeight / 4);
}

}  // namespace
}  // namespace simrip::render
