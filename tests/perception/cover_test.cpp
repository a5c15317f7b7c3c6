// SimRip — what hides an object in a frame: another object in front of it or touching it in the
// image, the robot's self-image between the camera and it, the user's hand over it; and what
// does not: objects apart, the arm beside the view, and the head and gripper behind the camera
// they carry.
#include "perception/cover.hpp"

#include <gtest/gtest.h>

#include "robot/inverse_kinematics.hpp"
#include "robot/kinematics.hpp"
#include "world/self_image.hpp"

namespace simrip {
namespace {

ObjectState Ball(ObjectId id, const Vec3& position, double radius = 0.025) {
  ObjectState object;
  object.id = id;
  object.properties.shape = Shape::kBall;
  object.properties.radius = radius;
  object.body.position = position;
  return object;
}

//! The camera of the objecter's tests: 0.6 m above the robot's side, looking at the table's middle.
render::Camera TableCamera() {
  return {render::IntrinsicsFromHorizontalFov(640, 480, 1.0), *render::LookAt({-0.45, 0.0, 0.6}, {0.05, 0.0, 0.0})};
}

RobotReading ReadingOf(const JointVector& q) {
  RobotReading reading;
  for (int i = 0; i < kJointCount; ++i) reading.joints[i] = static_cast<float>(q[i]);
  return reading;
}

//! The arm leaning over the table toward the user, its third link 0.3 m up, in front of TableCamera.
JointVector Leaning() {
  JointVector q = JointVector::Zero();
  q[1] = 1.0;
  return q;
}

//! Where a ball resting on the table lies behind the middle of `link` as `camera` sees it.
Vec3 BehindLink(const WorldModel& model, const render::Camera& camera, const JointVector& q, int link) {
  const Eigen::Vector3d eye = camera.X_WC.translation();
  const Eigen::Vector3d through = ForwardKinematics(SelfImageArm(model), q).link_centre_W[link];
  const Eigen::Vector3d p = eye + (0.025 - eye.z()) / (through.z() - eye.z()) * (through - eye);
  return {p.x(), p.y(), 0.025};
}

TEST(FrameCoverTest, ObjectsApartAreInPlainView) {
  WorldState belief;
  belief.objects = {Ball(1, {0.0, 0.0, 0.025}), Ball(2, {0.0, 0.2, 0.025})};
  const FrameCover cover(TableCamera(), WorldModel{}, belief, std::nullopt, 3.0);
  EXPECT_FALSE(cover.Covered(1));
  EXPECT_FALSE(cover.Covered(2));
  EXPECT_FALSE(cover.Covered(7)) << "an object the model does not have";
}

TEST(FrameCoverTest, AnObjectBehindAnotherAndTheOneInFrontAreBothCovered) {
  // Seen low along the row, the far ball stands behind the near one; in front, the near one's
  // region runs into the far one's, so neither is in plain view.
  const render::Camera low{TableCamera().intrinsics, *render::LookAt({-0.45, 0.0, 0.1}, {0.2, 0.0, 0.0})};
  WorldState belief;
  belief.objects = {Ball(1, {-0.1, 0.0, 0.025}), Ball(2, {0.1, 0.0, 0.025}), Ball(3, {0.0, 0.25, 0.025})};
  const FrameCover cover(low, WorldModel{}, belief, std::nullopt, 3.0);
  EXPECT_TRUE(cover.Covered(1));
  EXPECT_TRUE(cover.Covered(2));
  EXPECT_FALSE(cover.Covered(3));
  belief.objects[1].status = ObjectStatus::kGone;
  EXPECT_FALSE(FrameCover(low, WorldModel{}, belief, std::nullopt, 3.0).Covered(1)) << "gone objects hide nothing";
}

TEST(FrameCoverTest, TheSelfImageBetweenTheCameraAndAnObjectCoversIt) {
  const WorldModel model;
  const render::Camera camera = TableCamera();
  WorldState belief;
  belief.objects = {Ball(1, BehindLink(model, camera, Leaning(), 2)), Ball(2, {0.1, 0.25, 0.025})};
  EXPECT_FALSE(FrameCover(camera, model, belief, std::nullopt, 3.0).Covered(1)) << "no proprioception yet";
  belief.robot = ReadingOf(Leaning());
  const FrameCover cover(camera, model, belief, std::nullopt, 3.0);
  EXPECT_TRUE(cover.Covered(1));
  EXPECT_FALSE(cover.Covered(2));
}

TEST(FrameCoverTest, TheArmBesideTheViewHidesNothing) {
  // Standing straight up, the arm passes 0.15 m behind TableCamera's eye and crosses the plane
  // of its pinhole 0.2 m away: wide as it would look there, it is out of the view.
  WorldState belief;
  belief.robot = ReadingOf(JointVector::Zero());
  belief.objects = {Ball(1, {-0.25, 0.0, 0.025}), Ball(2, {0.1, 0.25, 0.025})};
  const FrameCover cover(TableCamera(), WorldModel{}, belief, std::nullopt, 3.0);
  EXPECT_FALSE(cover.Covered(1));
  EXPECT_FALSE(cover.Covered(2));
}

TEST(FrameCoverTest, TheHeadAndGripperBehindTheirOwnCameraHideNothing) {
  const WorldModel model;
  const ArmModel arm = SelfImageArm(model);
  const IkResult look = SolveLookAt(arm, {0.0, 0.0, 0.0}, JointVector::Zero());
  ASSERT_TRUE(look.ok());
  const render::Camera camera{render::IntrinsicsFromHorizontalFov(640, 480, arm.camera.horizontal_fov),
                              ForwardKinematics(arm, look.q).X_WC};
  WorldState belief;
  belief.robot = ReadingOf(look.q);
  belief.objects = {Ball(1, {0.0, 0.0, 0.025}), Ball(2, {0.1, -0.15, 0.025})};
  const FrameCover cover(camera, model, belief, std::nullopt, 3.0);
  EXPECT_FALSE(cover.Covered(1));
  EXPECT_FALSE(cover.Covered(2));
}

TEST(FrameCoverTest, TheUsersHandOverAnObjectCoversIt) {
  const render::Camera camera = TableCamera();
  WorldState belief;
  belief.objects = {Ball(1, {0.0, 0.0, 0.025})};
  const Eigen::Vector2d uv = *render::Project(camera, {0.0, 0.0, 0.025});
  // The box ends a few pixels short of the ball's centre: the ball's edge is under it.
  const cv::Rect beside(static_cast<int>(uv.x()) + 8, static_cast<int>(uv.y()) - 40, 80, 80);
  EXPECT_TRUE(FrameCover(camera, WorldModel{}, belief, beside, 3.0).Covered(1));
  const cv::Rect away(static_cast<int>(uv.x()) + 120, static_cast<int>(uv.y()) - 40, 80, 80);
  EXPECT_FALSE(FrameCover(camera, WorldModel{}, belief, away, 3.0).Covered(1));
}

TEST(FrameCoverTest, ObjectsAtNamesTheObjectsWhoseImageHoldsAPoint) {
  WorldState belief;
  belief.objects = {Ball(1, {0.0, 0.0, 0.025}), Ball(2, {0.045, 0.0, 0.025}), Ball(3, {0.0, 0.25, 0.025})};
  const FrameCover cover(TableCamera(), WorldModel{}, belief, std::nullopt, 3.0);
  EXPECT_EQ(cover.ObjectsAt({0.0225, 0.0, 0.025}), (std::vector<ObjectId>{1, 2})) << "where the two touch";
  EXPECT_EQ(cover.ObjectsAt({0.0, 0.25, 0.025}), (std::vector<ObjectId>{3}));
  EXPECT_TRUE(cover.ObjectsAt({0.0, -0.2, 0.025}).empty());
}

}  // namespace
}  // namespace simrip
