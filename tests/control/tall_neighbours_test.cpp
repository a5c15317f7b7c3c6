// SimRip — touches, grasps and carries beside piles taller than the fingers are long, against
// the plant: the head turns clear of a pile's top where the fingers come down beside it, and
// what the arm carries passes above the pile. The truth's contacts judge.
#include <gtest/gtest.h>

#include <cmath>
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

//! Two blocks stacked at `at`: `least` to 5.5 cm each, the top one as a put "on" leaves it.
struct Pile {
  PlantObjectSpec under, top;
  Standing believed;  //!< as the model would believe it, off by up to 2 mm
};

Pile MakePile(const Eigen::Vector2d& at, std::mt19937_64& random, double least = 0.045) {
  std::uniform_real_distribution<double> unit(least, 0.055);
  Pile pile{Token(false, unit(random), at), Token(false, unit(random), at), {}};
  pile.top.position.z() = pile.under.size.z() + pile.top.size.z() / 2.0;
  std::uniform_real_distribution<double> error(-0.002, 0.002);
  const Eigen::Vector2d off(error(random), error(random));
  pile.believed = {{at + off, pile.under.size.head<2>()}, pile.under.size.z() + pile.top.size.z()};
  return pile;
}

void AddPile(Plant& plant, const Pile& pile) {
  plant.AddObject(pile.under);
  plant.AddObject(pile.top);
}

TEST(TallNeighboursTest, ATouchBesideAPileTurnsTheHeadClearOfItsTop) {
  // Seeded: a 3 cm ball with a pile 10-11 cm tall 9-9.6 cm from it, within 10° of W's y: the
  // head's bottom, a finger's length over the ball's top, is lower than the pile's top, and
  // the head closing along y (as the arm starts) would meet it.
  std::mt19937_64 random(61);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 4; ++trial) {
    Plant plant(ReadyConfig(trial + 1));
    const Eigen::Vector2d at(-0.22 + 0.1 * unit(random), -0.15 + 0.3 * unit(random));
    const double heading = (trial % 2 == 0 ? 0.5 : -0.5) * M_PI + (20.0 * unit(random) - 10.0) * M_PI / 180.0;
    const double apart = 0.09 + 0.006 * unit(random);
    const Pile pile = MakePile(at + apart * Eigen::Vector2d(std::cos(heading), std::sin(heading)), random, 0.05);
    const PlantObjectIndex ball = plant.AddObject(Token(true, 0.03, at));
    AddPile(plant, pile);
    ArmController controller(plant.config().arm, plant.sensors());
    Skills skills(controller);
    skills.KnowSurroundings({pile.believed, Standing{{at, {0.03, 0.03}}, 0.03}});
    const PlantTruth truth(plant);
    const ProcedureOutcome touch = RunProcedure(plant, *skills.Touch(Eigen::Vector3d(at.x(), at.y(), 0.03)));
    EXPECT_TRUE(touch.ok()) << "trial " << trial << ": " << touch.reason;
    for (const std::string& strike : StrikesBesides(truth, ball)) ADD_FAILURE() << "trial " << trial << ": " << strike;
  }
}

TEST(TallNeighboursTest, ATouchOfABallHemmedInByAPileLeansItsHeadAwayFromIt) {
  // Seeded: a 3 cm ball with a pile 10-11 cm tall 7-8 cm from it, all round: the head, 10 cm
  // across at its narrowest, cannot come straight down beside the pile whichever way it turns.
  std::mt19937_64 random(73);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 4; ++trial) {
    Plant plant(ReadyConfig(trial + 1));
    const Eigen::Vector2d at(-0.22 + 0.1 * unit(random), -0.15 + 0.3 * unit(random));
    const double heading = 2.0 * M_PI * unit(random), apart = 0.07 + 0.01 * unit(random);
    const Pile pile = MakePile(at + apart * Eigen::Vector2d(std::cos(heading), std::sin(heading)), random, 0.05);
    const PlantObjectIndex ball = plant.AddObject(Token(true, 0.03, at));
    AddPile(plant, pile);
    ArmController controller(plant.config().arm, plant.sensors());
    Skills skills(controller);
    const std::vector<Standing> around{pile.believed, Standing{{at, {0.03, 0.03}}, 0.03}};
    skills.KnowSurroundings(around);
    const Eigen::Vector3d top(at.x(), at.y(), 0.03);
    for (int turn = 0; turn < 12; ++turn) {
      const double a = turn * M_PI / 12.0;
      const HandPose straight_down{top, -Eigen::Vector3d::UnitZ(), {std::cos(a), std::sin(a), 0.0}};
      ASSERT_LT(HandRoom(plant.config().arm, straight_down, std::span(around).first(1)), 0.0)
          << "trial " << trial << ": the head fits straight down";
    }
    const PlantTruth truth(plant);
    const ProcedureOutcome touch = RunProcedure(plant, *skills.Touch(top));
    EXPECT_TRUE(touch.ok()) << "trial " << trial << ": " << touch.reason;
    for (const std::string& strike : StrikesBesides(truth, ball)) ADD_FAILURE() << "trial " << trial << ": " << strike;
  }
}

TEST(TallNeighboursTest, AGraspBesideAPileClosesTheWayThatKeepsTheHeadOffItsTop) {
  // Seeded: a 3-4 cm token with a pile 6-6.5 cm off it along y. The fingers have room closing
  // along y, where a grasp closes by choice, but the head is 14 cm wide that way.
  std::mt19937_64 random(67);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 3; ++trial) {
    Plant plant(ReadyConfig(trial + 1));
    const Eigen::Vector2d at(-0.22 + 0.1 * unit(random), -0.15 + 0.3 * unit(random));
    const double size = 0.03 + 0.01 * unit(random), side = trial % 2 == 0 ? 1.0 : -1.0;
    Pile pile = MakePile(at, random);
    const double apart = 0.06 + 0.005 * unit(random) + pile.under.size.y() / 2.0;
    pile = MakePile(at + Eigen::Vector2d(0.0, side * apart), random);
    const PlantObjectSpec target = Token(trial == 1, size, at);
    const PlantObjectIndex index = plant.AddObject(target);
    AddPile(plant, pile);
    ArmController controller(plant.config().arm, plant.sensors());
    Skills skills(controller);
    skills.KnowSurroundings({pile.believed});
    const PlantTruth truth(plant);
    const std::vector<Footprint> around{pile.believed.footprint};
    const ProcedureOutcome grasp = RunProcedure(plant, *skills.Grasp(target.position, target.size, 1.0, around));
    ASSERT_TRUE(grasp.ok()) << "trial " << trial << ": " << grasp.reason;
    EXPECT_EQ(skills.holding()->spread.axis, 0) << "trial " << trial << ": closed along x";
    for (const std::string& strike : StrikesBesides(truth, index)) ADD_FAILURE() << "trial " << trial << ": " << strike;
  }
}

TEST(TallNeighboursTest, ASpotToSetDownBesideAPileMustLeaveTheHeadRoom) {
  // A 3 cm token held (its fingers closing along y), a pile 11 cm tall: a spot 8.5 cm from the
  // pile's centre along y puts the head, 14 cm along y, 1 cm into the pile's top; the same
  // distance along x, where the head is 10 cm, leaves it 1 cm clear.
  Plant plant(ReadyConfig());
  const PlantObjectSpec held = Token(true, 0.03, {-0.2, -0.15});
  plant.AddObject(held);
  ArmController controller(plant.config().arm, plant.sensors());
  Skills skills(controller);
  ASSERT_TRUE(RunProcedure(plant, *skills.Grasp(held.position, held.size)).ok());
  ASSERT_TRUE(RunProcedure(plant, *skills.Lift(0.08)).ok());
  ASSERT_EQ(skills.holding()->spread.axis, 1);
  const Eigen::Vector2d pile(-0.15, 0.05);
  const std::vector<Standing> around{{{pile, {0.05, 0.05}}, 0.11}};
  const Eigen::Vector2d along_y = pile - Eigen::Vector2d(0.0, 0.085), along_x = pile - Eigen::Vector2d(0.085, 0.0);
  EXPECT_TRUE(skills.CanSetDown(along_y)) << "the arm reaches it";
  EXPECT_FALSE(skills.CanSetDown(along_y, around)) << "the head would meet the pile's top";
  EXPECT_TRUE(skills.CanSetDown(along_x, around));
  const std::vector<Standing> low{{{pile, {0.05, 0.05}}, 0.05}};
  EXPECT_TRUE(skills.CanSetDown(along_y, low)) << "a token 5 cm tall stays under the head";
}

TEST(TallNeighboursTest, WhatTheArmCarriesPassesAboveAPileOnItsWay) {
  // Seeded: a token lifted 8 cm, carried across a pile 9-11 cm tall that stands midway on the
  // straight way to where it is put.
  std::mt19937_64 random(71);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 3; ++trial) {
    Plant plant(ReadyConfig(trial + 1));
    const Eigen::Vector2d middle(-0.2 + 0.08 * unit(random), -0.1 + 0.2 * unit(random));
    const double heading = 2.0 * M_PI * unit(random);
    const Eigen::Vector2d step = 0.12 * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    const PlantObjectSpec held = Token(trial == 1, 0.03 + 0.015 * unit(random), middle - step);
    const Pile pile = MakePile(middle, random);
    const PlantObjectIndex index = plant.AddObject(held);
    AddPile(plant, pile);
    ArmController controller(plant.config().arm, plant.sensors());
    Skills skills(controller);
    skills.KnowSurroundings({pile.believed});
    const PlantTruth truth(plant);
    ASSERT_TRUE(RunProcedure(plant, *skills.Grasp(held.position, held.size)).ok()) << "trial " << trial;
    ASSERT_TRUE(RunProcedure(plant, *skills.Lift(0.08)).ok()) << "trial " << trial;
    const Eigen::Vector2d place = middle + step;
    const ProcedureOutcome put = RunProcedure(plant, *skills.Put({place.x(), place.y(), held.size.z() / 2.0}));
    EXPECT_TRUE(put.ok()) << "trial " << trial << ": " << put.reason;
    EXPECT_LT((truth.object(index).position.head<2>() - place).norm(), 0.01) << "trial " << trial;
    for (const std::string& strike : StrikesBesides(truth, index)) ADD_FAILURE() << "trial " << trial << ": " << strike;
  }
}

}  // namespace
}  // namespace simrip
