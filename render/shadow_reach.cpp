#include "render/shadow_reach.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "render/shadow_map.hpp"

namespace simrip::render {
namespace {

//! Below this sine of the light's elevation, shadows are long enough to cross the whole view.
constexpr double kLowestLight = 0.05;

//! A caster whose bottom is this far below the table top has fallen off it, metres.
constexpr double kFallen = 0.01;

//! The corners of a primitive's bounding box in W.
std::array<Eigen::Vector3d, 8> Corners(const Primitive& primitive) {
  const BoundingBox bounds = BoundsOf(primitive);
  std::array<Eigen::Vector3d, 8> corners;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d sign((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0);
    corners[i] = bounds.X_WB * bounds.half.cwiseProduct(sign);
  }
  return corners;
}

}  // namespace

void MarkShadowReach(const Drawing& drawing, const Camera& camera, const Eigen::Vector3d& toward_light_W,
                     double softness, cv::Mat& reach) {
  const Intrinsics& k = camera.intrinsics;
  reach.create(k.height, k.width, CV_8UC1);
  const Eigen::Vector3d l = toward_light_W.normalized();
  if (l.z() < kLowestLight) {
    reach.setTo(255);
    return;
  }
  reach.setTo(0);
  const Eigen::Isometry3d X_CW = camera.X_WC.inverse(Eigen::Isometry);
  // The light's direction, and for a soft light four more: the corners of a square about it
  // whose sides touch the light's disc, so the sweeps hold the penumbra.
  std::vector<Eigen::Vector3d> sweeps{l};
  if (softness > 0.0) {
    const Eigen::Vector3d across = l.unitOrthogonal(), other = l.cross(across);
    const double corner = std::tan(softness) * std::sqrt(2.0);
    for (const Eigen::Vector3d& e : std::array<Eigen::Vector3d, 4>{across, -across, other, -other}) {
      const Eigen::Vector3d d = (l + corner * e).normalized();
      if (d.z() >= kLowestLight) sweeps.push_back(d);
    }
  }
  const double floor_z = drawing.floor ? drawing.floor->z : -kNearDepth;
  std::vector<Eigen::Vector3d> volume;  // in C
  std::vector<cv::Point> image;
  for (const Primitive& primitive : drawing.primitives) {
    if (!primitive.casts_shadow) continue;
    const std::array<Eigen::Vector3d, 8> corners = Corners(primitive);
    double bottom = corners[0].z();
    for (const Eigen::Vector3d& c : corners) bottom = std::min(bottom, c.z());
    // Shadows fall on the table top and what stands on it (a resting token sinks a hair into
    // the table); a caster fallen below it shades the floor.
    const double plane = bottom >= -kFallen ? 0.0 : floor_z;
    volume.clear();
    // Each corner swept along the light from the highest receiver's height (or its own, if
    // lower) down to the plane; the shadow on any height between lies in the hull of the two.
    // Starting there, not at the caster, keeps the reach of one that holds the camera (the
    // head) to what the camera sees of its shadow.
    const auto swept = [](const Eigen::Vector3d& c, const Eigen::Vector3d& d, double z) {
      return Eigen::Vector3d(c - std::max(0.0, (c.z() - z) / d.z()) * d);
    };
    for (const Eigen::Vector3d& c : corners) {
      for (const Eigen::Vector3d& d : sweeps) {
        volume.push_back(X_CW * swept(c, d, plane + kHighestShadowReceiver));
        volume.push_back(X_CW * swept(c, d, plane));
      }
    }
    // The hull clipped at the near plane: the points in front, and where the segments between a
    // point in front and one behind cross the plane.
    image.clear();
    const auto project = [&](const Eigen::Vector3d& p) {
      image.emplace_back(cvRound(k.fx * p.x() / p.z() + k.cx), cvRound(k.fy * p.y() / p.z() + k.cy));
    };
    for (const Eigen::Vector3d& p : volume) {
      if (p.z() >= kNearDepth) project(p);
    }
    for (const Eigen::Vector3d& front : volume) {
      if (front.z() < kNearDepth) continue;
      for (const Eigen::Vector3d& behind : volume) {
        if (behind.z() >= kNearDepth) continue;
        const double s = (front.z() - kNearDepth) / (front.z() - behind.z());
        project(front + s * (behind - front));
      }
    }
    if (image.empty()) continue;
    // Clamped far outside, so a point near the near plane cannot overflow the rasteriser.
    const int bound = 4 * (k.width + k.height);
    for (cv::Point& p : image) p = {std::clamp(p.x, -bound, bound), std::clamp(p.y, -bound, bound)};
    std::vector<cv::Point> hull;
    cv::convexHull(image, hull);
    cv::fillConvexPoly(reach, hull, cv::Scalar(255), cv::LINE_8);
  }
  // A pixel's bilinear and penumbra tests reach past the hull by a little: one pixel's margin.
  cv::dilate(reach, reach, cv::Mat());
}

}  // namespace simrip::render
