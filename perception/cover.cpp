#include "perception/cover.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "robot/kinematics.hpp"
#include "world/self_image.hpp"

namespace simrip {
namespace {

//! Segments are cut this far in front of the pinhole, metres: nearer, a part's image is larger
//! than the frame anyway, and the projection would blow up.
constexpr double kMinDepth = 0.01;

Eigen::Vector3d ToEigen(const Vec3& v) { return {v[0], v[1], v[2]}; }

double Cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }

double PointToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double SegmentToSegment(const ImageCapsule& s, const ImageCapsule& t) {
  const Eigen::Vector2d d = s.b - s.a, e = t.b - t.a;
  const bool crossing = Cross(d, t.a - s.a) * Cross(d, t.b - s.a) < 0.0 && Cross(e, s.a - t.a) * Cross(e, s.b - t.a) < 0.0;
  if (crossing) return 0.0;
  return std::min({PointToSegment(s.a, t.a, t.b), PointToSegment(s.b, t.a, t.b), PointToSegment(t.a, s.a, s.b),
                   PointToSegment(t.b, s.a, s.b)});
}

double PointToRect(const Eigen::Vector2d& p, const cv::Rect& box) {
  const double dx = std::max({box.x - p.x(), 0.0, p.x() - (box.x + box.width - 1)});
  const double dy = std::max({box.y - p.y(), 0.0, p.y() - (box.y + box.height - 1)});
  return std::hypot(dx, dy);
}

//! The radius of a sphere holding the whole object.
double BoundingRadius(const ObjectProperties& properties) {
  return properties.shape == Shape::kBall ? properties.radius : 0.5 * ToEigen(properties.size).norm();
}

//! Cuts the segment p0_C–p1_C to the part within `radius` of the camera's view (the pyramid
//! through the image's edges, in front of kMinDepth): the rest cannot reach into the image,
//! and a part passing beside the pinhole would otherwise look as wide as the frame. False if
//! nothing is left.
bool ClipToView(const render::Intrinsics& k, double radius, Eigen::Vector3d& p0_C, Eigen::Vector3d& p1_C) {
  // Inward normals of the four sides, each through the pinhole, and the near plane's.
  const std::array<Eigen::Vector3d, 4> sides{Eigen::Vector3d(k.fx, 0.0, k.cx + 0.5).normalized(),
                                             Eigen::Vector3d(-k.fx, 0.0, k.width - 0.5 - k.cx).normalized(),
                                             Eigen::Vector3d(0.0, k.fy, k.cy + 0.5).normalized(),
                                             Eigen::Vector3d(0.0, -k.fy, k.height - 0.5 - k.cy).normalized()};
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector3d d = p1_C - p0_C;
  // Keeps the t where n · p(t) + offset >= 0.
  const auto keep = [&](const Eigen::Vector3d& n, double offset) {
    const double at0 = n.dot(p0_C) + offset, slope = n.dot(d);
    if (slope == 0.0) return at0 >= 0.0;
    const double t = -at0 / slope;
    if (slope > 0.0) t0 = std::max(t0, t);
    if (slope < 0.0) t1 = std::min(t1, t);
    return t0 <= t1;
  };
  for (const Eigen::Vector3d& n : sides) {
    if (!keep(n, radius)) return false;
  }
  if (!keep(Eigen::Vector3d::UnitZ(), -kMinDepth)) return false;
  const Eigen::Vector3d start = p0_C + t0 * d, end = p0_C + t1 * d;
  p0_C = start;
  p1_C = end;
  return true;
}

//! The segment p0_C–p1_C, of `radius` metres, in the image; none if it cannot reach into it.
std::optional<ImageCapsule> Project(const render::Intrinsics& k, Eigen::Vector3d p0_C, Eigen::Vector3d p1_C,
                                    double radius) {
  if (!ClipToView(k, radius, p0_C, p1_C)) return std::nullopt;
  const auto pixel = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector2d(k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy);
  };
  // At its nearest end the part looks widest; the capsule holds the whole of it.
  return ImageCapsule{pixel(p0_C), pixel(p1_C), k.fx * radius / std::min(p0_C.z(), p1_C.z())};
}

}  // namespace

FrameCover::FrameCover(const render::Camera& camera, const WorldModel& model, const WorldState& belief,
                       const std::optional<cv::Rect>& hand_box, double margin_px)
    : camera_(camera), margin_px_(margin_px), hand_box_(hand_box) {
  const Eigen::Isometry3d X_CW = camera.X_WC.inverse();
  for (const ObjectState& object : belief.objects) {
    if (object.status == ObjectStatus::kGone) continue;
    const Eigen::Vector3d p_C = X_CW * ToEigen(object.body.position);
    if (auto disc = Project(camera.intrinsics, p_C, p_C, BoundingRadius(object.properties))) {
      objects_.push_back({object.id, *disc});
    }
  }
  if (belief.robot) AddSelfImage(model, *belief.robot);
  if (belief.user_head) AddSegment(ToEigen(*belief.user_head), ToEigen(*belief.user_head), model.user_head_radius);
}

void FrameCover::AddSegment(const Eigen::Vector3d& p0_W, const Eigen::Vector3d& p1_W, double radius) {
  const Eigen::Isometry3d X_CW = camera_.X_WC.inverse();
  if (auto capsule = Project(camera_.intrinsics, X_CW * p0_W, X_CW * p1_W, radius)) others_.push_back(*capsule);
}

void FrameCover::AddSelfImage(const WorldModel& model, const RobotReading& reading) {
  const ArmModel arm = SelfImageArm(model);
  const ArmFrames frames = ForwardKinematics(arm, SensedAngles(reading));
  // Each part as a segment along its own z, as wide as its cross-section's corners reach.
  const auto add_part = [&](const Eigen::Isometry3d& X_WP, double length, double radius) {
    const Eigen::Vector3d half = X_WP.linear().col(2) * (length / 2.0);
    AddSegment(X_WP.translation() - half, X_WP.translation() + half, radius);
  };
  for (int i = 0; i < kArmJoints; ++i) {
    Eigen::Isometry3d X_WL = frames.X_WL[i];
    X_WL.translation() = frames.link_centre_W[i];
    add_part(X_WL, arm.links[i].length, arm.links[i].radius);
  }
  add_part(frames.X_WH, arm.head_size.z(), 0.5 * arm.head_size.head<2>().norm());
  // The reading counts the gripper 0 open .. 1 closed.
  const double opening = (1.0 - static_cast<double>(reading.gripper)) * arm.gripper.max_opening;
  const double spacing = arm.FingerCentreSpacing(std::clamp(opening, arm.gripper.min_opening, arm.gripper.max_opening));
  const Eigen::Vector3d& finger = arm.gripper.finger_size;
  for (const double side : {1.0, -1.0}) {
    add_part(frames.X_WH * Eigen::Translation3d(0.0, side * spacing / 2.0, arm.GraspOffset()), finger.z(),
             0.5 * finger.head<2>().norm());
  }
}

bool FrameCover::Covered(ObjectId id) const {
  const auto self = std::find_if(objects_.begin(), objects_.end(), [&](const ObjectCapsule& o) { return o.id == id; });
  if (self == objects_.end()) return false;
  const ImageCapsule& disc = self->capsule;
  const auto touches = [&](const ImageCapsule& other) {
    return SegmentToSegment(disc, other) < disc.radius + other.radius + margin_px_;
  };
  for (const ObjectCapsule& other : objects_) {
    if (other.id != id && touches(other.capsule)) return true;
  }
  if (std::any_of(others_.begin(), others_.end(), touches)) return true;
  return hand_box_ && PointToRect(disc.a, *hand_box_) < disc.radius + margin_px_;
}

std::vector<ObjectId> FrameCover::ObjectsAt(const Eigen::Vector3d& p_W) const {
  std::vector<ObjectId> ids;
  const auto uv = render::Project(camera_, p_W);
  if (!uv) return ids;
  for (const ObjectCapsule& object : objects_) {
    if (PointToSegment(*uv, object.capsule.a, object.capsule.b) < object.capsule.radius + margin_px_) {
      ids.push_back(object.id);
    }
  }
  return ids;
}

}  // namespace simrip
