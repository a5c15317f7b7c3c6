// SimRip — the renderer's input checks.
#include "render/check.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace simrip::render {
namespace {

// Shortest readable form of a refused number (std::to_string prints 1e300 as 301 digits).
std::string Text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

bool Bounded(double value) { return std::abs(value) <= kMaxExtent; }  // false for NaN

bool Bounded(const Eigen::Vector3d& v) { return Bounded(v.x()) && Bounded(v.y()) && Bounded(v.z()); }

// Rigid means rotation plus translation: scaled or sheared poses would break the ray tests'
// unit-normal and depth arithmetic.
bool Rigid(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d R = X.linear();
  if (!R.allFinite() || !Bounded(Eigen::Vector3d(X.translation()))) return false;
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0.0;
}

bool ValidSize(double value) { return value >= 0.0 && value <= kMaxExtent; }  // false for NaN

std::string ImageSize(const Intrinsics& k) { return std::to_string(k.width) + "x" + std::to_string(k.height); }

std::expected<void, std::string> CheckShape(const Sphere& s) {
  if (!Bounded(s.p_WP)) return std::unexpected("sphere centre is not finite within kMaxExtent");
  if (!ValidSize(s.radius)) return std::unexpected("sphere radius " + Text(s.radius) + " is not in [0, kMaxExtent]");
  return {};
}

std::expected<void, std::string> CheckShape(const Box& b) {
  if (!Rigid(b.X_WP)) return std::unexpected("box pose is not a finite rigid transform");
  if (!ValidSize(b.size.x()) || !ValidSize(b.size.y()) || !ValidSize(b.size.z()))
    return std::unexpected("box size is not in [0, kMaxExtent] on every axis");
  return {};
}

std::expected<void, std::string> CheckShape(const Cylinder& c) {
  if (!Rigid(c.X_WP)) return std::unexpected("cylinder pose is not a finite rigid transform");
  if (!ValidSize(c.radius) || !ValidSize(c.length))
    return std::unexpected("cylinder radius or length is not in [0, kMaxExtent]");
  return {};
}

}  // namespace

std::expected<void, std::string> CheckCamera(const Camera& camera) {
  const Intrinsics& k = camera.intrinsics;
  if (k.width < 1 || k.height < 1 || k.width > kMaxImageSide || k.height > kMaxImageSide)
    return std::unexpected("image size " + ImageSize(k) + " is not within 1.." + std::to_string(kMaxImageSide) +
                           " on each side");
  if (static_cast<std::int64_t>(k.width) * k.height > kMaxImagePixels)
    return std::unexpected("image size " + ImageSize(k) + " exceeds " + std::to_string(kMaxImagePixels) + " pixels");
  if (!(k.fx > 0.0) || !(k.fy > 0.0) || !std::isfinite(k.fx) || !std::isfinite(k.fy))
    return std::unexpected("focal lengths fx=" + Text(k.fx) + " fy=" + Text(k.fy) + " are not finite and positive");
  if (!std::isfinite(k.cx) || !std::isfinite(k.cy)) return std::unexpected("principal point is not finite");
  if (!Rigid(camera.X_WC)) return std::unexpected("camera pose X_WC is not a finite rigid transform");
  return {};
}

std::expected<void, std::string> CheckDrawing(const Drawing& drawing) {
  if (drawing.primitives.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    return std::unexpected("more primitives than the id image can number");
  for (std::size_t i = 0; i < drawing.primitives.size(); ++i) {
    auto checked = std::visit([](const auto& shape) { return CheckShape(shape); }, drawing.primitives[i].shape);
    if (!checked) return std::unexpected("primitive " + std::to_string(i) + ": " + checked.error());
  }
  if (drawing.floor && !Bounded(drawing.floor->z)) return std::unexpected("floor height is not finite within kMaxExtent");
  const Eigen::Vector3d& l = drawing.light.toward_light_W;
  if (!l.allFinite() || !(l.norm() > 0.0)) return std::unexpected("light direction is zero or not finite");
  if (!(drawing.light.ambient >= 0.0 && drawing.light.ambient <= 1.0))
    return std::unexpected("ambient " + Text(drawing.light.ambient) + " is not in [0, 1]");
  if (!(drawing.light.softness >= 0.0 && drawing.light.softness <= kMaxSoftness))
    return std::unexpected("light softness " + Text(drawing.light.softness) + " is not in [0, " + Text(kMaxSoftness) + "] rad");
  for (const double channel : drawing.light.tint) {
    if (!(channel >= 0.0 && channel <= 1.0)) return std::unexpected("light tint " + Text(channel) + " is not in [0, 1]");
  }
  if (!(drawing.light.specular >= 0.0 && drawing.light.specular <= 1.0))
    return std::unexpected("light specular " + Text(drawing.light.specular) + " is not in [0, 1]");
  if (!(drawing.light.shininess >= kMinShininess && drawing.light.shininess <= kMaxShininess))
    return std::unexpected("light shininess " + Text(drawing.light.shininess) + " is not in [" + Text(kMinShininess) +
                           ", " + Text(kMaxShininess) + "]");
  return {};
}

}  // namespace simrip::render
