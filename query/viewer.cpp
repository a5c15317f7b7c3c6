// SimRip — a viewer's frame V in the table frame W.
#include "query/viewer.hpp"

#include <cstdio>
#include <utility>

namespace simrip {
namespace {

Eigen::Vector3d ToEigen(const Vec3& v) { return {v[0], v[1], v[2]}; }

QueryError Error(QueryError::Code code, std::string message) { return {code, std::move(message)}; }

std::string Seconds(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", t);
  return text;
}

//! The user faces the table centre: only the head's position is tracked, not its turn. A head
//! right above the centre (never seen in practice) faces the robot, as a seated user does.
Eigen::Isometry3d UserFrame(const Eigen::Vector3d& head_W) {
  if (auto X_WV = LevelFrame(head_W, -head_W)) return *X_WV;
  return *LevelFrame(head_W, -Eigen::Vector3d::UnitX());
}

//! Forward is the optical axis (H's +x) projected; looking nearly straight down it is the
//! image's up (H's +z, out along the arm), which points the same way for a camera without
//! roll and keeps "the top of the picture" forward where the gaze gives no direction.
Eigen::Isometry3d RobotFrame(const RobotView& robot) {
  const auto& q = robot.head_quaternion;
  const Eigen::Matrix3d R_WH = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  const Eigen::Vector3d p_WH = ToEigen(robot.head_position);
  if (auto X_WV = LevelFrame(p_WH, R_WH.col(0))) return *X_WV;
  return *LevelFrame(p_WH, R_WH.col(2));
}

//! Looking straight down or up, W's +x is forward, as render::LookAt makes it image-up.
QueryResult<Eigen::Isometry3d> LookFrame(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& look_W) {
  if ((look_W - eye_W).norm() < 1e-9) {
    return std::unexpected(Error(QueryError::Code::kBadRequest, "the look point is the viewer's own position; give look=x,y,z away from it"));
  }
  if (auto X_WV = LevelFrame(eye_W, look_W - eye_W)) return *X_WV;
  return *LevelFrame(eye_W, Eigen::Vector3d::UnitX());
}

}  // namespace

std::optional<ViewerKind> ParseViewerName(std::string_view name) {
  if (name == "user") return ViewerKind::kUser;
  if (name == "robot") return ViewerKind::kRobot;
  if (name == "top") return ViewerKind::kTop;
  return std::nullopt;
}

std::string ViewerName(const ViewerSpec& viewer) {
  switch (viewer.kind) {
    case ViewerKind::kUser: return "user";
    case ViewerKind::kRobot: return "robot";
    case ViewerKind::kTop: return "top";
    case ViewerKind::kEye: return "eye";
    case ViewerKind::kObject: return FormatObjectId(viewer.object);
  }
  std::unreachable();
}

std::optional<Eigen::Isometry3d> LevelFrame(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& forward_W) {
  const Eigen::Vector3d horizontal(forward_W.x(), forward_W.y(), 0.0);
  const double norm = forward_W.norm();
  if (norm == 0.0 || horizontal.norm() < kMinHorizontalGaze * norm) return std::nullopt;
  Eigen::Isometry3d X_WV = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d x = horizontal.normalized();
  X_WV.linear().col(0) = x;
  X_WV.linear().col(1) = Eigen::Vector3d::UnitZ().cross(x);
  X_WV.linear().col(2) = Eigen::Vector3d::UnitZ();
  X_WV.translation() = origin_W;
  return X_WV;
}

QueryResult<const ObjectView*> PresentObject(const WorldView& world, ObjectId id) {
  for (const ObjectView& object : world.objects) {
    if (object.id != id) continue;
    if (object.status == ObjectStatus::kGone) {
      return std::unexpected(Error(QueryError::Code::kUnknownObject,
                                   FormatObjectId(id) + " is gone from the model at t=" + Seconds(world.t) +
                                       "; ask an earlier t (see /v1/events?type=disappeared)"));
    }
    return &object;
  }
  return std::unexpected(Error(QueryError::Code::kUnknownObject,
                               FormatObjectId(id) + " is not in the model at t=" + Seconds(world.t) + " (see /v1/objects)"));
}

QueryResult<Eigen::Isometry3d> ViewerFrameAt(const WorldView& world, const ViewerSpec& viewer) {
  switch (viewer.kind) {
    case ViewerKind::kUser:
      if (!world.user_head) {
        return std::unexpected(Error(QueryError::Code::kNotYetSeen,
                                     "the user's head is not tracked at t=" + Seconds(world.t) +
                                         ": the robot has not seen the user by then; ask a later t, or use viewer=top "
                                         "or eye=x,y,z&look=x,y,z"));
      }
      return UserFrame(ToEigen(*world.user_head));
    case ViewerKind::kRobot:
      if (!world.robot) {
        return std::unexpected(Error(QueryError::Code::kNotYetSeen,
                                     "the robot's head pose is not known at t=" + Seconds(world.t) +
                                         ": no joint reading yet; ask a later t"));
      }
      return RobotFrame(*world.robot);
    case ViewerKind::kTop: {
      Eigen::Isometry3d X_WV = Eigen::Isometry3d::Identity();
      X_WV.translation() = Eigen::Vector3d(0.0, 0.0, kTopViewerHeight);
      return X_WV;
    }
    case ViewerKind::kEye: return LookFrame(viewer.eye_W, viewer.look_W);
    case ViewerKind::kObject: {
      const QueryResult<const ObjectView*> object = PresentObject(world, viewer.object);
      if (!object) return std::unexpected(object.error());
      return LookFrame(ToEigen((*object)->position), viewer.look_W);
    }
  }
  std::unreachable();
}

}  // namespace simrip
