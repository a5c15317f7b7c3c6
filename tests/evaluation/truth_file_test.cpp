// SimRip — tests of reading a truth file back: what the plant's TruthLog wrote is what
// TruthFile reads, and what is not a truth file is refused with the reason.
#include "evaluation/truth_file.hpp"

#include <fstream>

#include <gtest/gtest.h>

#include "plant/plant.hpp"
#include "plant/truth_log.hpp"
#include "tests/temp_folder.hpp"

namespace simrip {
namespace {

TEST(TruthFileTest, ReadsBackTheObjectsPosesArmAndContactsTheLogWrote) {
  testing::TempFolder folder("truth-file");
  const auto path = folder.path() / "t.truth.db";
  Plant plant{PlantConfig{}};
  PlantObjectSpec ball;
  ball.name = "red ball";
  ball.shape = PlantShape::kBall;
  ball.size = Eigen::Vector3d::Constant(0.06);
  ball.colour = {"red", {220, 40, 40}};
  ball.mass = 0.05;
  ball.position = {-0.1, 0.2, 0.03};
  plant.AddObject(ball);
  PlantObjectSpec block;
  block.name = "blue block";
  block.colour = {"blue", {40, 80, 220}};
  block.position = {0.05, -0.1, 0.025};
  block.velocity = {0.2, 0.0, 0.0};  // slides, so its two poses differ
  plant.AddObject(block);
  {
    TruthLog log(path);
    log.WriteObjects(plant);
    log.WriteState(plant, 0);
    for (int i = 0; i < 20; ++i) plant.Step(ActuatorCommand{});
    log.WriteState(plant, 10);
  }
  auto truth = TruthFile::Open(path);
  ASSERT_TRUE(truth.has_value()) << truth.error();
  ASSERT_EQ(truth->objects().size(), 2u);
  EXPECT_EQ(truth->objects()[0].name, "red ball");
  EXPECT_EQ(truth->objects()[0].shape, "ball");
  EXPECT_DOUBLE_EQ(truth->objects()[0].size.x(), 0.06);
  EXPECT_EQ(truth->objects()[1].colour, "blue");
  EXPECT_EQ(truth->LatestTick(), 10);
  const PlantTruth now(plant);
  const std::vector<TruePose> at_10 = truth->PosesAt(15);  // the latest sample at or before
  EXPECT_NEAR((at_10[1].position - now.object(1).position).norm(), 0.0, 1e-9);
  EXPECT_GT((truth->PosesAt(9)[1].position - at_10[1].position).norm(), 1e-3) << "tick 9 reads tick 0's sample";
  const auto robot = truth->RobotAt(10);
  ASSERT_TRUE(robot.has_value());
  EXPECT_NEAR((robot->joints - now.joint_angles()).norm(), 0.0, 1e-9);
  EXPECT_FALSE(truth->RobotAt(-1).has_value());
  EXPECT_TRUE(truth->Contacts(0, 10).empty()) << "nothing touched either object";
}

TEST(TruthFileTest, WhatIsNotATruthFileIsRefusedNamingIt) {
  testing::TempFolder folder("truth-file");
  const auto missing = TruthFile::Open(folder.path() / "none.truth.db");
  ASSERT_FALSE(missing.has_value());
  EXPECT_NE(missing.error().find("none.truth.db"), std::string::npos);
  const auto text = folder.path() / "notes.truth.db";
  std::ofstream(text) << "not a database at all, but long enough to look like a header to a careless reader";
  const auto refused = TruthFile::Open(text);
  ASSERT_FALSE(refused.has_value());
  EXPECT_NE(refused.error().find("not a truth file"), std::string::npos) << refused.error();
}

}  // namespace
}  // namespace simrip
