// SimRip — the pads' friction as a weld: when it holds, and that it lets go as friction would.
#include "plant/grip_weld.hpp"

#include <gtest/gtest.h>

#include "world/ode_runtime.hpp"

namespace simrip {
namespace {

constexpr double kStep = 0.005;

//! A hand held in place and a 0.1 kg block under gravity, in a world of their own.
class GripWeldTest : public ::testing::Test {
 protected:
  void SetUp() override {
    EnsureOdeReady();
    world_ = dWorldCreate();
    dWorldSetGravity(world_, 0, 0, -9.81);
    hand_ = dBodyCreate(world_);
    dBodySetKinematic(hand_);
    dBodySetPosition(hand_, 0, 0, 0.2);
    block_ = dBodyCreate(world_);
    dMass mass;
    dMassSetBoxTotal(&mass, 0.1, 0.04, 0.04, 0.04);
    dBodySetMass(block_, &mass);
    dBodySetPosition(block_, 0, 0, 0.1);
    weld_ = std::make_unique<GripWeld>(world_, 1.0);
  }
  void TearDown() override {
    weld_.reset();
    dWorldDestroy(world_);
  }

  //! Steps once, pushing the block with `push` newtons up, then tells the weld the step's loads.
  void Step(const std::vector<FingerLoad>& loads, double commanded, double push = 0.0) {
    dBodyAddForce(block_, 0, 0, push);
    dWorldStep(world_, kStep);
    weld_->Update(loads, commanded, hand_, {block_});
  }
  double BlockZ() const { return dBodyGetPosition(block_)[2]; }

  static std::vector<FingerLoad> Pinched(double each) { return {{0, 0, each, each}, {1, 0, each, each}}; }

  dWorldID world_ = nullptr;
  dBodyID hand_ = nullptr;
  dBodyID block_ = nullptr;
  std::unique_ptr<GripWeld> weld_;
};

TEST_F(GripWeldTest, BothFingersPressingHoldTheBlockWhereItIs) {
  Step(Pinched(6.0), 10.0);
  ASSERT_EQ(weld_->held(), PlantObjectIndex{0});
  const double held_at = BlockZ();
  for (int i = 0; i < 200; ++i) Step(Pinched(6.0), 10.0);
  EXPECT_EQ(weld_->held(), PlantObjectIndex{0});
  EXPECT_NEAR(BlockZ(), held_at, 1e-4) << "a second under gravity, the held block must not fall";
}

TEST_F(GripWeldTest, OneFingerALightTouchOrAnOpeningHandHoldNothing) {
  Step({{0, 0, 8.0, 8.0}}, 10.0);
  EXPECT_FALSE(weld_->held()) << "one finger alone";
  Step({{0, 0, 8.0, 0.0}, {1, 0, 8.0, 0.0}}, 10.0);
  EXPECT_FALSE(weld_->held()) << "fingertips pressing down on its top";
  Step(Pinched(4.0), 10.0);
  EXPECT_FALSE(weld_->held()) << "still closing: under half the commanded force";
  Step(Pinched(6.0), -3.0);
  EXPECT_FALSE(weld_->held()) << "opening";
  EXPECT_LT(BlockZ(), 0.1) << "nothing held, the block falls";
}

TEST_F(GripWeldTest, ALoadBeyondThePadsFrictionLetsTheBlockGo) {
  Step(Pinched(6.0), 10.0);
  ASSERT_TRUE(weld_->held());
  Step(Pinched(6.0), 10.0, 5.0);  // 5 N up, about 6 N on the weld: within 2 × 1.0 × 6 N
  EXPECT_TRUE(weld_->held());
  Step(Pinched(6.0), 10.0, 20.0);  // about 19 N: beyond 12 N
  EXPECT_FALSE(weld_->held());
  const double let_go_at = BlockZ();
  Step(Pinched(6.0), 10.0, 20.0);
  EXPECT_GT(BlockZ(), let_go_at) << "pushed up, no longer held";
}

TEST_F(GripWeldTest, AFingerThatStopsPressingOrFingersThatOpenLetGo) {
  Step(Pinched(6.0), 10.0);
  ASSERT_TRUE(weld_->held());
  Step({{0, 0, 6.0, 6.0}, {1, 0, 1.0, 1.0}}, 10.0);
  EXPECT_FALSE(weld_->held()) << "one finger slipped off";
  Step(Pinched(6.0), 10.0);
  ASSERT_TRUE(weld_->held());
  Step(Pinched(6.0), -3.0);
  EXPECT_FALSE(weld_->held()) << "the fingers open";
}

}  // namespace
}  // namespace simrip
