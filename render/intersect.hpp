// SimRip — exact ray tests against a sphere, a box and a capped cylinder, each in the shape's
// own frame. Inline because the render loop calls them once per covered pixel.
//
// Only entering hits count: a ray that starts inside (or on) a shape never hits it, so a
// camera mounted inside the robot's head box sees out through it, and the far side of a
// near-clipped shape stays invisible as in any rasteriser.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include <Eigen/Core>

namespace simrip::render {

struct Ray {
  Eigen::Vector3d origin;     //!< in the shape's frame
  Eigen::Vector3d direction;  //!< any non-zero length: t counts multiples of it
};

struct Hit {
  double t;                //!< the hit is origin + t * direction
  Eigen::Vector3d normal;  //!< unit outward normal there, in the shape's frame
};

//! The sphere of `radius` about `center`, hit where the ray enters it at t > t_min.
inline std::optional<Hit> IntersectSphere(const Ray& ray, const Eigen::Vector3d& center, double radius, double t_min) {
  if (!(radius > 0.0)) return std::nullopt;
  const Eigen::Vector3d oc = ray.origin - center;
  const double c = oc.squaredNorm() - radius * radius;
  const double b = oc.dot(ray.direction);
  if (c <= 0.0 || b >= 0.0) return std::nullopt;  // starts inside, or points away
  const double a = ray.direction.squaredNorm();
  const double disc = b * b - a * c;
  if (disc < 0.0) return std::nullopt;
  // The nearer root as c / (a * farther root): no cancellation when the ray grazes.
  const double t = c / (-b + std::sqrt(disc));
  if (t <= t_min) return std::nullopt;
  return Hit{t, (oc + t * ray.direction) / radius};
}

//! The box of half edge lengths `half` centred on the origin, axes along the frame's.
inline std::optional<Hit> IntersectBox(const Ray& ray, const Eigen::Vector3d& half, double t_min) {
  if (!(half.minCoeff() > 0.0)) return std::nullopt;
  double t_in = -std::numeric_limits<double>::infinity();
  double t_out = std::numeric_limits<double>::infinity();
  int entry_axis = -1;
  for (int k = 0; k < 3; ++k) {
    const double o = ray.origin[k], d = ray.direction[k];
    if (d == 0.0) {  // parallel to this slab: inside it for all t, or never
      if (std::abs(o) >= half[k]) return std::nullopt;
      continue;
    }
    double t0 = (-half[k] - o) / d, t1 = (half[k] - o) / d;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > t_in) {
      t_in = t0;
      entry_axis = k;
    }
    t_out = std::min(t_out, t1);
  }
  if (entry_axis < 0 || t_in > t_out || t_in <= t_min) return std::nullopt;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  normal[entry_axis] = ray.direction[entry_axis] > 0.0 ? -1.0 : 1.0;
  return Hit{t_in, normal};
}

//! The cylinder of `radius` about the z axis for |z| <= half_length, with both caps.
inline std::optional<Hit> IntersectCylinder(const Ray& ray, double radius, double half_length, double t_min) {
  if (!(radius > 0.0 && half_length > 0.0)) return std::nullopt;
  const Eigen::Vector3d& o = ray.origin;
  const Eigen::Vector3d& d = ray.direction;
  // The solid is the infinite cylinder cut by the slab |z| <= half_length: intersect the two
  // parameter intervals, remembering which one the ray entered last.
  double t_in = -std::numeric_limits<double>::infinity();
  double t_out = std::numeric_limits<double>::infinity();
  bool entered_cap = false;
  if (d.z() == 0.0) {
    if (std::abs(o.z()) >= half_length) return std::nullopt;
  } else {
    double t0 = (-half_length - o.z()) / d.z(), t1 = (half_length - o.z()) / d.z();
    if (t0 > t1) std::swap(t0, t1);
    t_in = t0;
    t_out = t1;
    entered_cap = true;
  }
  const double a = d.x() * d.x() + d.y() * d.y();
  const double c = o.x() * o.x() + o.y() * o.y() - radius * radius;
  if (a == 0.0) {  // parallel to the axis: inside the tube for all t, or never
    if (c >= 0.0) return std::nullopt;
  } else {
    const double b = o.x() * d.x() + o.y() * d.y();
    const double disc = b * b - a * c;
    if (disc < 0.0) return std::nullopt;
    const double s = std::sqrt(disc);
    const double t0 = (-b - s) / a;
    if (t0 > t_in) {
      t_in = t0;
      entered_cap = false;
    }
    t_out = std::min(t_out, (-b + s) / a);
  }
  if (t_in > t_out || t_in <= t_min) return std::nullopt;
  if (entered_cap) return Hit{t_in, Eigen::Vector3d(0.0, 0.0, d.z() > 0.0 ? -1.0 : 1.0)};
  const Eigen::Vector3d p = o + t_in * d;
  return Hit{t_in, Eigen::Vector3d(p.x() / radius, p.y() / radius, 0.0)};
}

}  // namespace simrip::render
