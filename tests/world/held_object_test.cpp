#include <cmath>

#include <gtest/gtest.h>

#include "robot/inverse_kinematics.hpp"
#include "robot/kinematics.hpp"
#include "world/codec.hpp"
#include "world/self_image.hpp"
#include "world/world.hpp"

namespace simrip {
namespace {

const Eigen::Vector3d kDown(0.0, 0.0, -1.0);
constexpr float kClosedOnBlock = 0.5f;  // a 5 cm block between fingers that open 10 cm

Eigen::Vector3d ToEigen(const Vec3& v) { return {v[0], v[1], v[2]}; }

//! The reading with the grasp point at `at`, the gripper pointing down.
RobotReading ReachingTo(const Eigen::Vector3d& at, float gripper) {
  const IkResult ik = SolveReach(SelfImageArm(WorldModel{}), ReachTarget{at, kDown, Eigen::Vector3d::UnitY()},
                                 JointVector::Zero());
  EXPECT_TRUE(ik.ok()) << at.transpose();
  RobotReading reading;
  for (int i = 0; i < kJointCount; ++i) reading.joints[i] = static_cast<float>(ik.q[i]);
  reading.gripper = gripper;
  return reading;
}

Eigen::Vector3d GraspPoint(const RobotReading& reading) {
  return ForwardKinematics(SelfImageArm(WorldModel{}), SensedAngles(reading)).grasp_W;
}

//! The head's rotation: a held object's offset from the grasp point turns with it.
Eigen::Matrix3d HeadRotation(const RobotReading& reading) {
  return ForwardKinematics(SelfImageArm(WorldModel{}), SensedAngles(reading)).X_WH.linear();
}

RobotReading Between(const RobotReading& a, const RobotReading& b, double s) {
  RobotReading r = b;
  for (int i = 0; i < kJointCount; ++i) r.joints[i] = static_cast<float>(a.joints[i] + s * (b.joints[i] - a.joints[i]));
  return r;
}

Observation BlockAppears(const Vec3& at) {
  Observation block;
  block.kind = ObservationKind::kAppear;
  block.properties = {Shape::kBlock, 0.0, {0.05, 0.05, 0.05}, {"blue", {40, 60, 220}}, 0.1};
  block.position = at;
  return block;
}

//! A block on the table under a gripper that reaches it (its reading snapped to the sensor's
//! floats, so the block lies at the grasp point as the world computes it), grasped.
class HeldObjectTest : public ::testing::Test {
 protected:
  void SetUp() override {
    at_table_ = ReachingTo({-0.15, 0.10, 0.025}, kClosedOnBlock);
    const Eigen::Vector3d g = GraspPoint(at_table_);
    TickInput appear;
    appear.robot = at_table_;
    appear.observations = {BlockAppears({g.x(), g.y(), 0.025})};
    Step(appear);
    for (int i = 0; i < 30; ++i) Step({});  // it settles and sleeps
    TickInput grasp;
    grasp.acts = {{RobotActKind::kGrasped, 1, 0.0}};
    Step(grasp);
  }

  void Step(const TickInput& input) { world_.Step(input, events_); }
  void Reading(const RobotReading& reading) {
    TickInput input;
    input.robot = reading;
    Step(input);
  }
  ObjectState Block() const { return *world_.Save().Find(1); }

  //! Carries the block from `from` to `to` in `ticks` ticks; returns the largest distance
  //! between the block and the gripper's grasp point plus `offset_H` (in the head's frame,
  //! turned with it) on the way.
  double Carry(const RobotReading& from, const RobotReading& to, int ticks, const Eigen::Vector3d& offset_H) {
    double worst = 0.0;
    for (int t = 1; t <= ticks; ++t) {
      const RobotReading r = Between(from, to, static_cast<double>(t) / ticks);
      Reading(r);
      worst = std::max(worst, (ToEigen(Block().body.position) - GraspPoint(r) - HeadRotation(r) * offset_H).norm());
    }
    return worst;
  }

  World world_{WorldModel{}};
  std::vector<Event> events_;
  RobotReading at_table_;
};

TEST_F(HeldObjectTest, AHeldObjectMovesWithTheGraspPoint) {
  ASSERT_EQ(world_.Save().held, 1u);
  const Eigen::Vector3d offset = ToEigen(Block().body.position) - GraspPoint(at_table_);
  EXPECT_LT(offset.norm(), 0.005) << "grasped where it lay";
  const RobotReading up = ReachingTo({-0.10, -0.05, 0.20}, kClosedOnBlock);
  EXPECT_LT(Carry(at_table_, up, 100, HeadRotation(at_table_).transpose() * offset), 1e-6);
  // Its velocity is the carried point's: the grasp point's, turned with the gripper.
  const RobotReading on = ReachingTo({-0.12, 0.05, 0.20}, kClosedOnBlock);
  const Eigen::Vector3d was = ToEigen(Block().body.position);
  Reading(on);
  const double dt = WorldModel{}.dt_seconds();
  const Eigen::Vector3d v = ToEigen(Block().body.linear_velocity);
  EXPECT_LT((v - (ToEigen(Block().body.position) - was) / dt).norm(), 1e-9);
  const Eigen::Vector3d gripper_v = (GraspPoint(on) - GraspPoint(up)) / dt;
  EXPECT_LT((v - gripper_v).norm(), 0.01 * gripper_v.norm());
  for (int i = 0; i < 100; ++i) Step({});  // held still in the air: no gravity, no sleep
  const Eigen::Vector3d turned = HeadRotation(on) * HeadRotation(at_table_).transpose() * offset;
  EXPECT_LT((ToEigen(Block().body.position) - GraspPoint(on) - turned).norm(), 1e-6);
  EXPECT_EQ(Block().status, ObjectStatus::kVisible);
}

TEST_F(HeldObjectTest, AReleasedObjectRestsOnTheTableWhereTheGripperLetItGo) {
  const RobotReading above = ReachingTo({-0.05, -0.15, 0.15}, kClosedOnBlock);
  Carry(at_table_, above, 80, Eigen::Vector3d::Zero());
  TickInput release;
  release.acts = {{RobotActKind::kReleased, 1, 0.0}};
  Step(release);
  EXPECT_FALSE(world_.Save().held.has_value());
  const Eigen::Vector3d g = GraspPoint(above);
  ObjectState block = Block();
  EXPECT_NEAR(block.body.position[0], g.x(), 0.005);
  EXPECT_NEAR(block.body.position[1], g.y(), 0.005);
  EXPECT_DOUBLE_EQ(block.body.position[2], 0.025);
  EXPECT_EQ(block.body.linear_velocity, (Vec3{0.0, 0.0, 0.0}));
  for (int i = 0; i < 100; ++i) Step({});
  block = Block();
  EXPECT_NEAR(block.body.position[2], 0.025, 0.001) << "it rests there";
  EXPECT_LT(ToEigen(block.body.linear_velocity).norm(), 1e-3);
}

TEST_F(HeldObjectTest, AnObjectReleasedOverAnotherRestsOnItsTop) {
  const RobotReading over = ReachingTo({-0.10, 0.0, 0.12}, kClosedOnBlock);
  const Eigen::Vector3d g = GraspPoint(over);
  TickInput other;
  other.observations = {BlockAppears({g.x(), g.y(), 0.025})};
  Step(other);
  Carry(at_table_, over, 80, Eigen::Vector3d::Zero());
  TickInput release;
  release.acts = {{RobotActKind::kReleased, 1, 0.0}};
  Step(release);
  ObjectState block = Block();
  EXPECT_NEAR(block.body.position[0], g.x(), 0.005);
  EXPECT_NEAR(block.body.position[1], g.y(), 0.005);
  EXPECT_NEAR(block.body.position[2], 0.075, 0.001) << "on top of the other block";
  EXPECT_EQ(block.body.linear_velocity, (Vec3{0.0, 0.0, 0.0}));
  for (int i = 0; i < 100; ++i) Step({});
  EXPECT_NEAR(Block().body.position[2], 0.075, 0.002) << "and stays there";
}

TEST_F(HeldObjectTest, GraspingAnotherLetsTheFirstGoWhereItIs) {
  const RobotReading up = ReachingTo({-0.10, -0.05, 0.20}, kClosedOnBlock);
  Carry(at_table_, up, 60, Eigen::Vector3d::Zero());
  const Vec3 carried = Block().body.position;
  TickInput other;
  other.observations = {BlockAppears({-0.20, -0.20, 0.025})};
  other.acts = {{RobotActKind::kGrasped, 2, 0.0}};
  Step(other);
  EXPECT_EQ(world_.Save().held, 2u);
  for (int i = 0; i < 50; ++i) Step({});
  EXPECT_NEAR(Block().body.position[0], carried[0], 0.002);
  EXPECT_NEAR(Block().body.position[2], 0.025, 0.001) << "on the table, not left in the air";
}

TEST_F(HeldObjectTest, VisionNeverLosesOrMovesAHeldObject) {
  const RobotReading up = ReachingTo({-0.15, 0.0, 0.25}, kClosedOnBlock);
  Carry(at_table_, up, 60, Eigen::Vector3d::Zero());
  const Vec3 carried = Block().body.position;
  Observation unseen;
  unseen.kind = ObservationKind::kUnseen;
  unseen.object = 1;
  unseen.unseen_status = ObjectStatus::kOutOfView;
  unseen.position = Vec3{0.3, 0.3, 0.025};  // a drift vision inferred
  Observation seen = unseen;
  seen.kind = ObservationKind::kUpdate;
  seen.by_hand = true;
  Observation removed = unseen;
  removed.kind = ObservationKind::kRemove;
  for (const Observation& o : {unseen, removed, seen, removed}) {
    TickInput input;
    input.observations = {o};
    Step(input);
    const ObjectState block = Block();
    EXPECT_NE(block.status, ObjectStatus::kGone);
    EXPECT_NE(block.status, ObjectStatus::kOutOfView) << "in the fingers, not lost";
    EXPECT_EQ(block.body.position, carried);
    EXPECT_FALSE(block.carried) << "no hand carries what the robot holds";
  }
  EXPECT_EQ(Block().status, ObjectStatus::kVisible);
  EXPECT_EQ(world_.Save().held, 1u);
}

TEST_F(HeldObjectTest, ASaveMidHoldReplaysBitForBit) {
  const RobotReading up = ReachingTo({-0.10, -0.05, 0.20}, kClosedOnBlock);
  const RobotReading down = ReachingTo({-0.22, -0.10, 0.06}, kClosedOnBlock);
  std::vector<TickInput> inputs(161);
  for (int t = 0; t < 60; ++t) inputs[t].robot = Between(at_table_, up, (t + 1) / 60.0);
  for (int t = 0; t < 60; ++t) inputs[60 + t].robot = Between(up, down, (t + 1) / 60.0);
  inputs[120].acts = {{RobotActKind::kReleased, 1, 0.0}};
  const WorldState mid = DecodeState(EncodeState(world_.Save())).value();
  std::vector<Bytes> states;
  for (const TickInput& input : inputs) {
    Step(input);
    states.push_back(EncodeState(world_.Save()));
  }
  World replay(WorldModel{}, mid);
  // Twice: into a fresh world, then over the same bodies, the released block held again.
  for (int pass = 0; pass < 2; ++pass) {
    replay.Restore(mid);
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      replay.Step(inputs[i], events_);
      ASSERT_EQ(EncodeState(replay.Save()), states[i]) << "pass " << pass << ", " << i + 1 << " ticks after the save";
    }
  }
}

}  // namespace
}  // namespace simrip
