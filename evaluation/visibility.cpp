#include "evaluation/visibility.hpp"

#include <stdexcept>

#include "plant/head_camera.hpp"
#include "plant/plant_config.hpp"
#include "plant/true_drawing.hpp"
#include "render/palette.hpp"
#include "render/render.hpp"
#include "robot/kinematics.hpp"

namespace simrip {
namespace {

render::Primitive ObjectPrimitive(const TrueObject& object, const TruePose& pose) {
  if (object.shape == "ball") return {render::Sphere{pose.position, object.size.x() / 2.0}, {}};
  render::Box box;
  box.X_WP = Eigen::Translation3d(pose.position) * pose.orientation;
  box.size = object.size;
  return {box, {}};
}

}  // namespace

TruthScene PlantTruthScene() {
  const PlantConfig config;
  const HeadCamera camera({}, config.arm, 1);
  return {config.arm, config.table_size, config.floor_z, camera.intrinsics()};
}

Eigen::Isometry3d TrueCameraPose(const TruthScene& scene, const TrueRobot& robot) {
  return ForwardKinematics(scene.arm, robot.joints).X_WC;
}

bool InImage(const TruthScene& scene, const Eigen::Isometry3d& X_WC, const Eigen::Vector3d& point, double margin) {
  const std::optional<Eigen::Vector2d> pixel = render::Project(render::Camera{scene.intrinsics, X_WC}, point);
  if (!pixel) return false;
  const double width = scene.intrinsics.width, height = scene.intrinsics.height;
  return pixel->x() >= margin * width && pixel->x() <= (1.0 - margin) * width && pixel->y() >= margin * height &&
         pixel->y() <= (1.0 - margin) * height;
}

std::vector<int> VisiblePixels(const TruthScene& scene, const std::vector<TrueObject>& objects,
                               const std::vector<TruePose>& poses, const TrueRobot& robot) {
  render::Drawing drawing;
  drawing.primitives.push_back(render::MakeTable(scene.table_size, render::kTableColour));
  drawing.floor = render::Floor{scene.floor_z, render::kFloorColour};
  for (std::size_t i = 0; i < objects.size(); ++i) drawing.primitives.push_back(ObjectPrimitive(objects[i], poses[i]));
  const ArmFrames frames = ForwardKinematics(scene.arm, robot.joints);
  AddArmPrimitives(scene.arm, frames, frames.X_WH, robot.gripper_opening, drawing);
  const auto rendering = render::RenderWithIds(drawing, render::Camera{scene.intrinsics, frames.X_WC});
  if (!rendering) throw std::invalid_argument("cannot render the truth: " + rendering.error());
  std::vector<int> pixels(objects.size(), 0);
  const cv::Mat& ids = rendering->ids;
  for (int r = 0; r < ids.rows; ++r) {
    for (int c = 0; c < ids.cols; ++c) {
      const int id = ids.at<std::int32_t>(r, c) - 1;  // primitive 0 is the table
      if (id >= 0 && id < static_cast<int>(objects.size())) ++pixels[id];
    }
  }
  return pixels;
}

}  // namespace simrip
