#include "plant/true_drawing.hpp"

#include "robot/kinematics.hpp"
#include "render/palette.hpp"

namespace simrip {
namespace {

render::Primitive ObjectPrimitive(const PlantObjectSpec& spec, const ObjectTruth& truth) {
  // The tokens are glossy plastic.
  const render::Rgb colour = spec.colour.rgb;
  if (spec.shape == PlantShape::kBall) return {render::Sphere{truth.position, spec.size.x() / 2.0}, colour, true, true};
  render::Box box;
  box.X_WP = Eigen::Translation3d(truth.position) * truth.orientation;
  box.size = spec.size;
  return {box, colour, true, true};
}

//! The person across the table: a head, and a hand whose fingers hang from the palm's back edge.
void AddUser(const UserSpec& user, const PlantTruth& truth, render::Drawing& drawing) {
  drawing.primitives.push_back({render::Sphere{truth.user_head(), user.head_radius}, render::kSkinColour});
  const Eigen::Isometry3d X_W_hand = truth.user_hand();
  drawing.primitives.push_back({render::Box{X_W_hand, user.palm_size}, render::kSkinColour});
  const Eigen::Vector3d fingers_offset(-(user.palm_size.x() + user.fingers_size.x()) / 2.0, 0.0,
                                       user.palm_size.z() / 2.0 - user.fingers_size.z() / 2.0);
  drawing.primitives.push_back({render::Box{X_W_hand * Eigen::Translation3d(fingers_offset), user.fingers_size}, render::kSkinColour});
}

}  // namespace

void AddArmPrimitives(const ArmModel& arm, const ArmFrames& frames, const Eigen::Isometry3d& X_WH,
                      double gripper_opening, render::Drawing& drawing) {
  for (int i = 0; i < kArmJoints; ++i) {
    render::Cylinder link;
    link.X_WP = frames.X_WL[i];
    link.X_WP.translation() = frames.link_centre_W[i];
    link.radius = arm.links[i].radius;
    link.length = arm.links[i].length;
    drawing.primitives.push_back({link, render::kArmColour});
  }
  drawing.primitives.push_back({render::Box{X_WH, arm.head_size}, render::kHeadColour});
  const double spacing = arm.FingerCentreSpacing(gripper_opening);
  for (const double side : {1.0, -1.0}) {
    render::Box finger;
    finger.X_WP = X_WH * Eigen::Translation3d(0.0, side * spacing / 2.0, arm.GraspOffset());
    finger.size = arm.gripper.finger_size;
    drawing.primitives.push_back({finger, render::kArmColour});
  }
}

render::Drawing TrueDrawing(const Plant& plant) {
  const PlantTruth truth(plant);
  render::Drawing drawing;
  drawing.primitives.push_back(render::MakeTable(plant.config().table_size, render::kTableColour));
  drawing.floor = render::Floor{plant.config().floor_z, render::kFloorColour};
  drawing.background = render::kBackgroundColour;
  drawing.light = LightAt(plant.config(), static_cast<double>(plant.sensors().tick) * kControlPeriodSeconds);
  for (PlantObjectIndex i = 0; i < truth.object_count(); ++i) {
    drawing.primitives.push_back(ObjectPrimitive(truth.object_spec(i), truth.object(i)));
  }
  const ArmModel& arm = plant.config().arm;
  AddArmPrimitives(arm, ForwardKinematics(arm, truth.joint_angles()), truth.head_pose(), truth.gripper_opening(), drawing);
  AddUser(plant.config().user, truth, drawing);
  return drawing;
}

}  // namespace simrip
