// SimRip — tests of what the camera could see, decided from the truth: a token where the
// camera looks is seen, one hidden behind a taller block or outside the image is not.
#include "evaluation/visibility.hpp"

#include <gtest/gtest.h>

#include "plant/head_camera.hpp"
#include "plant/plant.hpp"
#include "robot/inverse_kinematics.hpp"
#include "robot/kinematics.hpp"

namespace simrip {
namespace {

TruthScene DefaultScene() {
  const PlantConfig config;
  const HeadCamera camera({}, config.arm, 1);
  return TruthScene{config.arm, config.table_size, config.floor_z, camera.intrinsics()};
}

//! The point at height `z` on the camera's optical axis, with the robot at rest.
Eigen::Vector3d OnTheAxis(const TruthScene& scene, const TrueRobot& robot, double z) {
  const Eigen::Isometry3d X_WC = ForwardKinematics(scene.arm, robot.joints).X_WC;
  const Eigen::Vector3d eye = X_WC.translation();
  const Eigen::Vector3d axis = X_WC.linear().col(2);
  return eye + axis * ((z - eye.z()) / axis.z());
}

//! The robot with its camera turned to a point on the table in front of it.
TrueRobot LookingAtTheTable(const TruthScene& scene) {
  const IkResult look = SolveLookAt(scene.arm, {-0.15, 0.0, 0.0}, JointVector::Zero());
  EXPECT_TRUE(look.ok());
  TrueRobot robot;
  robot.joints = look.q;
  return robot;
}

TEST(VisibilityTest, ATokenOnTheAxisIsSeenAndOneBehindATallerBlockOrOutOfViewIsNot) {
  const TruthScene scene = DefaultScene();
  const TrueRobot robot = LookingAtTheTable(scene);
  const Eigen::Vector3d ahead = OnTheAxis(scene, robot, 0.0225);
  ASSERT_LT(ahead.head<2>().norm(), 0.6) << "the resting camera looks at the table";
  std::vector<TrueObject> objects = {{0, "token", "ball", Eigen::Vector3d::Constant(0.045), "red", 0.1}};
  std::vector<TruePose> poses = {{ahead, Eigen::Quaterniond::Identity()}};
  const int alone = VisiblePixels(scene, objects, poses, robot)[0];
  EXPECT_GT(alone, kSeenPixels * 4);

  // A 12 cm block on the line from the camera to the token, resting on the table.
  objects.push_back({1, "wall", "block", Eigen::Vector3d::Constant(0.12), "blue", 0.5});
  const Eigen::Vector3d between = OnTheAxis(scene, robot, 0.09);
  poses.push_back({{between.x(), between.y(), 0.06}, Eigen::Quaterniond::Identity()});
  const std::vector<int> hidden = VisiblePixels(scene, objects, poses, robot);
  EXPECT_LT(hidden[0], kSeenPixels) << "the block hides the token";
  EXPECT_GT(hidden[1], alone) << "and is seen itself";

  poses[0].position = {0.0, 3.0, 0.0225};  // far off the table's side
  EXPECT_EQ(VisiblePixels(scene, objects, poses, robot)[0], 0);
}

TEST(VisibilityTest, APointIsInTheImageOnTheAxisAndNotBehindTheCameraOrPastTheMargin) {
  const TruthScene scene = DefaultScene();
  const TrueRobot robot = LookingAtTheTable(scene);
  const Eigen::Isometry3d X_WC = TrueCameraPose(scene, robot);
  EXPECT_TRUE(X_WC.isApprox(ForwardKinematics(scene.arm, robot.joints).X_WC));
  const Eigen::Vector3d ahead = OnTheAxis(scene, robot, 0.0);
  EXPECT_TRUE(InImage(scene, X_WC, ahead, 0.1));
  const Eigen::Vector3d behind = X_WC.translation() - (ahead - X_WC.translation());
  EXPECT_FALSE(InImage(scene, X_WC, behind, 0.0)) << "behind the camera";
  // A point 45% of the image's width right of the centre, at the axis's depth: in the whole
  // image, not in its inner 80%.
  const double depth = (X_WC.inverse() * ahead).z();
  const Eigen::Vector3d right = X_WC * Eigen::Vector3d(0.45 * scene.intrinsics.width * depth / scene.intrinsics.fx, 0.0, depth);
  EXPECT_TRUE(InImage(scene, X_WC, right, 0.0));
  EXPECT_FALSE(InImage(scene, X_WC, right, 0.1));
}

}  // namespace
}  // namespace simrip
