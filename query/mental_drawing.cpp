// SimRip — synthetic vision of the mental model.
#include "query/mental_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <opencv2/imgcodecs.hpp>

#include "query/episode_clock.hpp"
#include "render/palette.hpp"
#include "render/render.hpp"
#include "robot/kinematics.hpp"
#include "world/self_image.hpp"

namespace simrip {
namespace {

//! The top view frames the table with this much room around it.
constexpr double kTopMargin = 1.15;

Eigen::Vector3d ToEigen(const Vec3& v) { return {v[0], v[1], v[2]}; }


render::Primitive ObjectPrimitive(const ObjectState& object) {
  const ObjectProperties& p = object.properties;
  const render::Rgb colour = p.color.rgb;
  const Eigen::Vector3d centre = ToEigen(object.body.position);
  if (p.shape == Shape::kBall) return {render::Sphere{centre, p.radius}, colour};
  const auto& q = object.body.quaternion;  // w, x, y, z as ODE keeps it
  render::Box box;
  box.X_WP = Eigen::Translation3d(centre) * Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
  box.size = ToEigen(p.size);
  return {box, colour};
}

ArmFrames SelfImageFrames(const WorldState& state, const WorldModel& model) {
  return ForwardKinematics(SelfImageArm(model), SensedAngles(state.robot.value_or(RobotReading{})));
}

void AddSelfImage(const WorldState& state, const WorldModel& model, render::Drawing& drawing) {
  const ArmFrames frames = SelfImageFrames(state, model);
  for (int i = 0; i < kJointCount; ++i) {
    render::Cylinder link;
    link.X_WP = frames.X_WL[i];
    link.X_WP.translation() = frames.link_centre_W[i];
    link.radius = model.link_radius;
    link.length = model.link_lengths[i];
    drawing.primitives.push_back({link, render::kArmColour});
  }
  drawing.primitives.push_back({render::Box{frames.X_WH, ToEigen(model.head_size)}, render::kHeadColour});
}

QueryResult<void> CheckSize(const ViewSpec& view) {
  if (view.width < kMinViewWidth || view.width > kMaxViewWidth) {
    return std::unexpected(BadRequestError("width=" + std::to_string(view.width) + " is outside " +
                                      std::to_string(kMinViewWidth) + ".." + std::to_string(kMaxViewWidth) +
                                      "; give a width in pixels within those bounds"));
  }
  if (view.height < kMinViewHeight || view.height > kMaxViewHeight) {
    return std::unexpected(BadRequestError("height=" + std::to_string(view.height) + " is outside " +
                                      std::to_string(kMinViewHeight) + ".." + std::to_string(kMaxViewHeight) +
                                      "; give a height in pixels within those bounds"));
  }
  return {};
}

//! A camera of `intrinsics` at eye_W whose optical axis passes through look_W.
QueryResult<render::Camera> Looking(const render::Intrinsics& intrinsics, const Eigen::Vector3d& eye_W,
                                    const Eigen::Vector3d& look_W) {
  if (!eye_W.allFinite() || !look_W.allFinite()) {
    return std::unexpected(BadRequestError("eye and look must be finite points x,y,z in metres"));
  }
  auto X_WC = render::LookAt(eye_W, look_W);
  if (!X_WC) return std::unexpected(BadRequestError("eye and look are the same point; look somewhere away from the eye"));
  return render::Camera{intrinsics, *X_WC};
}

//! The height above the table centre at which the table, with kTopMargin, fills the image
//! along its tighter side: the table's y runs across the image, its x up it.
double TopViewHeight(const WorldModel& model, const render::Intrinsics& k) {
  const double across = model.table_size[1] / 2.0 * kTopMargin;
  const double up = model.table_size[0] / 2.0 * kTopMargin;
  return std::max(across * k.fx / (k.width / 2.0), up * k.fy / (k.height / 2.0));
}

}  // namespace

render::Drawing MentalDrawing(const WorldState& state, const WorldModel& model, bool with_user_head) {
  render::Drawing drawing;
  drawing.primitives.push_back(render::MakeTable(ToEigen(model.table_size), render::kTableColour));
  drawing.floor = render::Floor{model.floor_z, render::kFloorColour};
  drawing.background = render::kBackgroundColour;
  drawing.light = render::Light{Eigen::Vector3d(0.3, 0.4, 1.0), 0.35};
  for (const ObjectState& object : state.objects) {
    if (object.status != ObjectStatus::kGone) drawing.primitives.push_back(ObjectPrimitive(object));
  }
  AddSelfImage(state, model, drawing);
  if (with_user_head && state.user_head) {
    drawing.primitives.push_back({render::Sphere{ToEigen(*state.user_head), model.user_head_radius}, render::kSkinColour});
  }
  return drawing;
}

QueryResult<render::Camera> ViewCamera(const WorldState& state, const WorldModel& model, const ViewSpec& view) {
  if (auto sized = CheckSize(view); !sized) return std::unexpected(sized.error());
  const ViewerSpec& viewer = view.viewer;
  const render::Intrinsics intrinsics =
      render::IntrinsicsFromHorizontalFov(view.width, view.height, kViewHorizontalFov);
  const double t = EpisodeClock(model.dt).SecondsOf(state.tick);
  switch (viewer.kind) {
    case ViewerKind::kRobot: {
      const ArmModel arm = SelfImageArm(model);
      return render::Camera{render::IntrinsicsFromHorizontalFov(view.width, view.height, arm.camera.horizontal_fov),
                            SelfImageFrames(state, model).X_WC};
    }
    case ViewerKind::kUser:
      if (!state.user_head) {
        // not_yet_seen, as query/viewer.hpp answers for relations: the user is seen later or never.
        return std::unexpected(QueryError{QueryError::Code::kNotYetSeen,
                                          "no user is tracked at t=" + FormatSeconds(t) +
                                              "; use viewer=robot or top, or a time when the user was seen"});
      }
      return Looking(intrinsics, ToEigen(*state.user_head), Eigen::Vector3d::Zero());
    case ViewerKind::kTop:
      return Looking(intrinsics, Eigen::Vector3d(0.0, 0.0, TopViewHeight(model, intrinsics)), Eigen::Vector3d::Zero());
    case ViewerKind::kEye: return Looking(intrinsics, viewer.eye_W, viewer.look_W);
    case ViewerKind::kObject: {
      const ObjectState* object = state.Find(viewer.object);
      if (object == nullptr || object->status == ObjectStatus::kGone) {
        return std::unexpected(QueryError{QueryError::Code::kUnknownObject,
                                          FormatObjectId(viewer.object) + " is not in the model at t=" +
                                              FormatSeconds(t) + "; see /v1/objects?t=" + FormatSeconds(t)});
      }
      // From inside its own body every ray leaves it, so the object does not hide the view.
      return Looking(intrinsics, ToEigen(object->body.position), viewer.look_W);
    }
  }
  std::unreachable();
}

QueryResult<std::vector<unsigned char>> RenderViewPng(const WorldState& state, const WorldModel& model,
                                                      const ViewSpec& view) {
  const QueryResult<render::Camera> camera = ViewCamera(state, model, view);
  if (!camera) return std::unexpected(camera.error());
  render::Rendering rendering;
  const render::Drawing drawing = MentalDrawing(state, model, view.viewer.kind != ViewerKind::kUser);
  if (auto drawn = render::RenderImageInto(drawing, *camera, rendering); !drawn) {
    // Only a state the renderer cannot draw (a body flung beyond its bounds) gets here.
    return std::unexpected(QueryError{QueryError::Code::kInternal, "the view could not be drawn: " + drawn.error()});
  }
  std::vector<unsigned char> png;
  // OpenCV's defaults on purpose: unasked, it encodes with zlib level 1, RLE and only the SUB
  // filter, 0.7 ms at 320x240 (bench/render_view_bench.cpp); naming any level makes libpng
  // try every filter per row, 1.5 ms or more, to save 15-40 % of a 10 KB image.
  if (!cv::imencode(".png", rendering.image, png)) {
    return std::unexpected(QueryError{QueryError::Code::kInternal, "the view could not be encoded as PNG"});
  }
  return png;
}

}  // namespace simrip
