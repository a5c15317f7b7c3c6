// SimRip — viewer frames: where each viewer stands, which way is forward and left, and what
// happens when a viewer has no gaze or is not known yet.
#include "query/viewer.hpp"

#include <gtest/gtest.h>

#include "plant/scenarios/layout.hpp"
#include "render/camera.hpp"
#include "robot/kinematics.hpp"

namespace simrip {
namespace {

using Code = QueryError::Code;

void ExpectNear(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tolerance = 1e-9) {
  EXPECT_LT((actual - expected).norm(), tolerance) << "actual " << actual.transpose() << ", expected "
                                                   << expected.transpose();
}

//! X_WV is level, orthonormal and right-handed: +x forward, +y left, +z up.
void ExpectLevelFrame(const Eigen::Isometry3d& X_WV) {
  const Eigen::Matrix3d R = X_WV.linear();
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  ExpectNear(R.col(2), Eigen::Vector3d::UnitZ());
}

RobotView RobotWithHead(const Eigen::Isometry3d& X_WH) {
  RobotView robot;
  const Eigen::Vector3d p = X_WH.translation();
  const Eigen::Quaterniond q(X_WH.linear());
  robot.head_position = {p.x(), p.y(), p.z()};
  robot.head_quaternion = {q.w(), q.x(), q.y(), q.z()};
  return robot;
}

WorldView WorldWithObject(ObjectStatus status) {
  WorldView world;
  world.t = 1.5;
  ObjectView object;
  object.id = 4;
  object.position = {0.1, 0.0, 0.03};
  object.status = status;
  world.objects.push_back(object);
  return world;
}

TEST(ViewerTest, NamesRoundTrip) {
  EXPECT_EQ(ParseViewerName("user"), ViewerKind::kUser);
  EXPECT_EQ(ParseViewerName("robot"), ViewerKind::kRobot);
  EXPECT_EQ(ParseViewerName("top"), ViewerKind::kTop);
  EXPECT_FALSE(ParseViewerName("Top"));
  EXPECT_FALSE(ParseViewerName("eye")) << "an eye viewer is named by eye=&look=";
  EXPECT_EQ(ViewerName({ViewerKind::kUser, {}, {}, 0}), "user");
  EXPECT_EQ(ViewerName({ViewerKind::kEye, {}, {}, 0}), "eye");
  EXPECT_EQ(ViewerName({ViewerKind::kObject, {}, {}, 12}), "o12");
}

TEST(ViewerTest, ALevelFrameProjectsTheGazeOntoTheTable) {
  const auto X_WV = LevelFrame({1.0, 2.0, 0.5}, {0.0, 2.0, -3.0});
  ASSERT_TRUE(X_WV);
  ExpectLevelFrame(*X_WV);
  ExpectNear(X_WV->linear().col(0), Eigen::Vector3d::UnitY());
  ExpectNear(X_WV->linear().col(1), -Eigen::Vector3d::UnitX());
  ExpectNear(X_WV->translation(), {1.0, 2.0, 0.5});
  EXPECT_FALSE(LevelFrame({0.0, 0.0, 1.0}, {0.0, 0.0, -1.0})) << "straight down has no forward";
  EXPECT_FALSE(LevelFrame({0.0, 0.0, 1.0}, {0.05, 0.0, -1.0})) << "within about 6 degrees of vertical";
  EXPECT_TRUE(LevelFrame({0.0, 0.0, 1.0}, {0.2, 0.0, -1.0}));
  EXPECT_FALSE(LevelFrame({0.0, 0.0, 1.0}, Eigen::Vector3d::Zero()));
}

TEST(ViewerTest, TheTopViewerLooksAlongWorldXFromAboveTheCentre) {
  const auto X_WV = ViewerFrameAt(WorldView{}, {ViewerKind::kTop, {}, {}, 0});
  ASSERT_TRUE(X_WV);
  EXPECT_TRUE(X_WV->linear().isIdentity(1e-12));
  ExpectNear(X_WV->translation(), {0.0, 0.0, kTopViewerHeight});
}

TEST(ViewerTest, TheSeatedUserFacesTheRobotSoTheirLeftIsMinusY) {
  WorldView world;
  world.user_head = Vec3{0.75, 0.0, 0.35};
  const auto X_WV = ViewerFrameAt(world, {ViewerKind::kUser, {}, {}, 0});
  ASSERT_TRUE(X_WV);
  ExpectLevelFrame(*X_WV);
  ExpectNear(X_WV->translation(), {0.75, 0.0, 0.35});
  ExpectNear(X_WV->linear().col(0), -Eigen::Vector3d::UnitX());
  const Eigen::Vector3d p_VO = X_WV->inverse() * Eigen::Vector3d(0.0, -0.2, 0.0);
  EXPECT_NEAR(p_VO.y(), 0.2, 1e-12) << "the robot's right is the user's left";
  EXPECT_NEAR(p_VO.x(), 0.75, 1e-12);
}

TEST(ViewerTest, AUserSeatedOffCentreFacesTheTableCentre) {
  WorldView world;
  world.user_head = Vec3{0.75, -0.4, 0.35};
  const auto X_WV = ViewerFrameAt(world, {ViewerKind::kUser, {}, {}, 0});
  ASSERT_TRUE(X_WV);
  ExpectNear(X_WV->linear().col(0), Eigen::Vector3d(-0.75, 0.4, 0.0).normalized());
  const Eigen::Vector3d p_V = X_WV->inverse() * Eigen::Vector3d::Zero();
  EXPECT_NEAR(p_V.y(), 0.0, 1e-12) << "the table centre is dead ahead";
  EXPECT_GT(p_V.x(), 0.0);
}

TEST(ViewerTest, WithoutATrackedUserHeadTheUserViewerIsNotYetSeen) {
  WorldView world;
  world.t = 0.3;
  const auto X_WV = ViewerFrameAt(world, {ViewerKind::kUser, {}, {}, 0});
  ASSERT_FALSE(X_WV);
  EXPECT_EQ(X_WV.error().code, Code::kNotYetSeen);
  EXPECT_NE(X_WV.error().message.find("t=0.30"), std::string::npos) << X_WV.error().message;
  EXPECT_NE(X_WV.error().message.find("viewer=top"), std::string::npos) << "it suggests another viewer";
  EXPECT_EQ(ViewerFrameAt(world, {ViewerKind::kRobot, {}, {}, 0}).error().code, Code::kNotYetSeen);
}

// Ripley watching a point on its left: the viewer looks along the camera's optical axis, and
// what the camera shows in the left half of its image is on the viewer's left.
TEST(ViewerTest, TheRobotLooksAlongItsCamerasOpticalAxis) {
  const ArmModel arm = ArmModel::Ripley();
  const ArmFrames frames = ForwardKinematics(arm, WatchPose(arm, {0.1, 0.25, 0.0}));
  WorldView world;
  world.robot = RobotWithHead(frames.X_WH);
  const auto X_WV = ViewerFrameAt(world, {ViewerKind::kRobot, {}, {}, 0});
  ASSERT_TRUE(X_WV);
  ExpectLevelFrame(*X_WV);
  ExpectNear(X_WV->translation(), frames.X_WH.translation(), 1e-9);
  Eigen::Vector3d axis_W = frames.X_WC.linear().col(2);
  axis_W.z() = 0.0;
  ExpectNear(X_WV->linear().col(0), axis_W.normalized(), 1e-9);
  const Eigen::Vector3d target_V = X_WV->inverse() * Eigen::Vector3d(0.1, 0.25, 0.0);
  EXPECT_NEAR(target_V.y(), 0.0, 1e-3) << "the watched point is dead ahead (WatchPose solves to a millimetre)";

  const render::Camera camera{render::IntrinsicsFromHorizontalFov(640, 480, arm.camera.horizontal_fov), frames.X_WC};
  for (const Eigen::Vector3d& p_W : {Eigen::Vector3d(0.0, 0.3, 0.0), Eigen::Vector3d(0.2, 0.2, 0.0),
                                     Eigen::Vector3d(0.1, 0.35, 0.05), Eigen::Vector3d(0.15, 0.15, 0.0)}) {
    const auto uv = render::Project(camera, p_W);
    ASSERT_TRUE(uv);
    const double y_V = (X_WV->inverse() * p_W).y();
    EXPECT_EQ(uv->x() < camera.intrinsics.cx, y_V > 0.0) << "point " << p_W.transpose() << " at u=" << uv->x();
  }
}

TEST(ViewerTest, ARobotLookingStraightDownTakesTheTopOfItsImageAsForward) {
  Eigen::Isometry3d X_WH = Eigen::Isometry3d::Identity();
  X_WH.linear().col(0) = -Eigen::Vector3d::UnitZ();  // the gaze
  X_WH.linear().col(1) = Eigen::Vector3d::UnitY();
  X_WH.linear().col(2) = Eigen::Vector3d::UnitX();   // image up, out along the arm
  X_WH.translation() = Eigen::Vector3d(-0.2, 0.1, 0.6);
  WorldView world;
  world.robot = RobotWithHead(X_WH);
  const auto X_WV = ViewerFrameAt(world, {ViewerKind::kRobot, {}, {}, 0});
  ASSERT_TRUE(X_WV);
  ExpectNear(X_WV->linear().col(0), Eigen::Vector3d::UnitX());
  ExpectNear(X_WV->translation(), {-0.2, 0.1, 0.6});
}

TEST(ViewerTest, AnEyeLooksTowardItsLookPoint) {
  const auto X_WV = ViewerFrameAt(WorldView{}, {ViewerKind::kEye, {0.5, 0.5, 0.4}, {0.0, 0.0, 0.0}, 0});
  ASSERT_TRUE(X_WV);
  ExpectLevelFrame(*X_WV);
  ExpectNear(X_WV->linear().col(0), Eigen::Vector3d(-1.0, -1.0, 0.0).normalized());
  ExpectNear(X_WV->translation(), {0.5, 0.5, 0.4});
}

TEST(ViewerTest, AnEyeStraightAboveItsLookPointFacesWorldX) {
  const auto X_WV = ViewerFrameAt(WorldView{}, {ViewerKind::kEye, {0.1, 0.1, 1.0}, {0.1, 0.1, 0.0}, 0});
  ASSERT_TRUE(X_WV);
  ExpectNear(X_WV->linear().col(0), Eigen::Vector3d::UnitX());
}

TEST(ViewerTest, AnEyeOnItsLookPointIsABadRequest) {
  const auto X_WV = ViewerFrameAt(WorldView{}, {ViewerKind::kEye, {0.1, 0.1, 1.0}, {0.1, 0.1, 1.0}, 0});
  ASSERT_FALSE(X_WV);
  EXPECT_EQ(X_WV.error().code, Code::kBadRequest);
}

TEST(ViewerTest, AnObjectViewerStandsAtTheObjectFacingItsLookPoint) {
  const auto X_WV = ViewerFrameAt(WorldWithObject(ObjectStatus::kOccluded), {ViewerKind::kObject, {}, {0.1, 0.5, 0.0}, 4});
  ASSERT_TRUE(X_WV);
  ExpectNear(X_WV->translation(), {0.1, 0.0, 0.03});
  ExpectNear(X_WV->linear().col(0), Eigen::Vector3d::UnitY());
  ExpectNear(X_WV->linear().col(1), -Eigen::Vector3d::UnitX());
}

TEST(ViewerTest, AGoneOrUnknownObjectCannotBeAViewer) {
  const auto gone = ViewerFrameAt(WorldWithObject(ObjectStatus::kGone), {ViewerKind::kObject, {}, {0.1, 0.5, 0.0}, 4});
  ASSERT_FALSE(gone);
  EXPECT_EQ(gone.error().code, Code::kUnknownObject);
  EXPECT_NE(gone.error().message.find("o4 is gone"), std::string::npos) << gone.error().message;
  const auto unknown = ViewerFrameAt(WorldWithObject(ObjectStatus::kVisible), {ViewerKind::kObject, {}, {0.1, 0.5, 0.0}, 5});
  ASSERT_FALSE(unknown);
  EXPECT_EQ(unknown.error().code, Code::kUnknownObject);
  EXPECT_NE(unknown.error().message.find("o5"), std::string::npos);
}

}  // namespace
}  // namespace simrip
