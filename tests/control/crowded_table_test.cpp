// SimRip — grasps and puts among close neighbours, against the plant: the fingers open only as
// wide as the believed neighbours leave room for and turn to the axis with room; the truth's
// contacts judge. (Puts beside another object: tests/soak/placement_trials_test.cpp.)
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "control/procedures.hpp"
#include "tests/control/plant_loop.hpp"

namespace simrip {
namespace {

using testing::ReadyConfig;
using testing::RunProcedure;
using testing::StrikesBesides;
using testing::Token;

//! How the model would believe a token: its footprint, off by up to `error` m.
Footprint Believed(const PlantObjectSpec& spec, std::mt19937_64& random, double error) {
  std::uniform_real_distribution<double> off(-error, error);
  return {spec.position.head<2>() + Eigen::Vector2d(off(random), off(random)), spec.size.head<2>()};
}

TEST(CrowdedTableTest, AGraspBetweenCloseNeighboursTouchesOnlyItsTarget) {
  // Seeded: a 3.5-5.5 cm token with neighbours 6-12 mm from both its y faces (where fingers
  // opened wide along y land) and a third 28-40 mm off one x face.
  std::mt19937_64 random(23);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 4; ++trial) {
    Plant plant(ReadyConfig(trial + 1));
    const double size = 0.035 + 0.02 * unit(random);
    const Eigen::Vector2d at(-0.22 + 0.1 * unit(random), -0.08 + 0.2 * unit(random));
    const PlantObjectSpec target = Token(trial % 2 == 1, size, at);
    const PlantObjectIndex index = plant.AddObject(target);
    std::vector<PlantObjectSpec> neighbours;
    for (const double side : {1.0, -1.0}) {
      const double other = 0.03 + 0.02 * unit(random), gap = 0.006 + 0.006 * unit(random);
      neighbours.push_back(Token(unit(random) < 0.5, other, at + Eigen::Vector2d(0.0, side * (size / 2 + gap + other / 2))));
    }
    const double third = 0.03 + 0.02 * unit(random), third_gap = 0.028 + 0.012 * unit(random);
    neighbours.push_back(Token(unit(random) < 0.5, third, at + Eigen::Vector2d(size / 2 + third_gap + third / 2, 0.0)));
    std::vector<Footprint> around;
    for (const PlantObjectSpec& spec : neighbours) {
      plant.AddObject(spec);
      around.push_back(Believed(spec, random, 0.002));
    }
    ArmController controller(plant.config().arm, plant.sensors());
    Skills skills(controller);
    const PlantTruth truth(plant);
    const Footprint believed = Believed(target, random, 0.002);
    const Eigen::Vector3d centre(believed.centre.x(), believed.centre.y(), size / 2.0);
    const ProcedureOutcome grasp = RunProcedure(plant, *skills.Grasp(centre, target.size, 1.0, around));
    ASSERT_TRUE(grasp.ok()) << "trial " << trial << ": " << grasp.reason;
    ASSERT_TRUE(RunProcedure(plant, *skills.Lift(0.08)).ok()) << "trial " << trial;
    EXPECT_GT(truth.object(index).position.z(), size / 2.0 + 0.07) << "trial " << trial << ": it rose in the fingers";
    EXPECT_EQ(skills.holding()->spread.axis, 0) << "trial " << trial << ": closed along x, where there is room";
    for (const std::string& strike : StrikesBesides(truth, index)) ADD_FAILURE() << "trial " << trial << ": " << strike;
  }
}

TEST(CrowdedTableTest, ATokenOnABlockIsGraspedWithTheFingertipsClearOfTheBlockUnderIt) {
  // Seeded: a 3-5 cm ball or block resting centred on a 4-6 cm block (a put "on" leaves them
  // so); the fingers come down round the top one only, and it rises off the block.
  std::mt19937_64 random(43);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 3; ++trial) {
    Plant plant(ReadyConfig(trial + 1));
    const Eigen::Vector2d at(-0.22 + 0.1 * unit(random), -0.1 + 0.2 * unit(random));
    const PlantObjectSpec under = Token(false, 0.04 + 0.02 * unit(random), at);
    PlantObjectSpec top = Token(trial % 2 == 1, 0.03 + 0.02 * unit(random), at);
    top.position.z() = under.size.z() + top.size.z() / 2.0;
    plant.AddObject(under);
    const PlantObjectIndex index = plant.AddObject(top);
    ArmController controller(plant.config().arm, plant.sensors());
    Skills skills(controller);
    const PlantTruth truth(plant);
    const Footprint believed = Believed(top, random, 0.002);
    const Eigen::Vector3d centre(believed.centre.x(), believed.centre.y(), top.position.z());
    const std::vector<Footprint> around = {Believed(under, random, 0.002)};
    const ProcedureOutcome grasp = RunProcedure(plant, *skills.Grasp(centre, top.size, 1.0, around));
    ASSERT_TRUE(grasp.ok()) << "trial " << trial << ": " << grasp.reason;
    ASSERT_TRUE(RunProcedure(plant, *skills.Lift(0.08)).ok()) << "trial " << trial;
    EXPECT_GT(truth.object(index).position.z() - top.size.z() / 2.0, under.size.z() + 0.02)
        << "trial " << trial << ": it rose clear of the block";
    for (const std::string& strike : StrikesBesides(truth, index)) ADD_FAILURE() << "trial " << trial << ": " << strike;
  }
}

TEST(CrowdedTableTest, ABlockTurnedOnTheTableIsGraspedOpenWiderOnceTheFingersMeetItsCorners) {
  // Seeded: a 5-5.5 cm block turned 25-40 degrees about the vertical, believed square to the
  // table's axes, with the fingers opening no wider than a crowded table lets them: they come
  // down on its corners, rise, open past its diagonal and come down around it; a put lets go
  // of it.
  std::mt19937_64 random(41);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 3; ++trial) {
    Plant plant(ReadyConfig(trial + 1));
    PlantObjectSpec block = Token(false, 0.05 + 0.005 * unit(random), {-0.2 + 0.08 * unit(random), -0.1 + 0.2 * unit(random)});
    const double turn = (25.0 + 15.0 * unit(random)) * M_PI / 180.0;
    block.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()));
    const PlantObjectIndex index = plant.AddObject(block);
    ArmController controller(plant.config().arm, plant.sensors());
    SkillOptions crowded;
    crowded.grip.margin = crowded.grip.min_margin;
    Skills skills(controller, crowded);
    const PlantTruth truth(plant);
    auto grasp = skills.Grasp(block.position, block.size);
    double widest = 0.0;
    while (!grasp->done()) {
      plant.Step(grasp->Tick(plant.sensors()));
      widest = std::max(widest, truth.gripper_opening());
    }
    ASSERT_TRUE(grasp->outcome()->ok()) << "trial " << trial << ": " << grasp->outcome()->reason;
    EXPECT_GT(widest, block.size.head<2>().norm() + 0.005) << "trial " << trial << ": it tried again, open past the diagonal";
    ASSERT_TRUE(RunProcedure(plant, *skills.Lift(0.08)).ok()) << "trial " << trial;
    EXPECT_GT(truth.object(index).position.z(), block.size.z() / 2.0 + 0.07) << "trial " << trial;
    // Held by its corners, wider than believed: the put opens past them and leaves it there.
    const Eigen::Vector3d place = block.position + Eigen::Vector3d(0.0, 0.08, 0.0);
    const ProcedureOutcome put = RunProcedure(plant, *skills.Put(place));
    ASSERT_TRUE(put.ok()) << "trial " << trial << ": " << put.reason;
    EXPECT_LT((truth.object(index).position - place).head<2>().norm(), 0.02) << "trial " << trial;
    EXPECT_LT(truth.object(index).position.z(), block.size.z() / 2.0 + 0.01) << "trial " << trial << ": it stayed down";
  }
}

}  // namespace
}  // namespace simrip
