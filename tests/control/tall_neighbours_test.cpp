// SimRip — touches, grasps and carries beside piles taller than the fingers are long, against
// the plant: the head turns clear of a pile's top where the fingers come down beside it, and
// what the arm carries passes above the pile. The truth's contacts judge.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <span>
#include <string>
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

//! Where a trial puts the pile's centre, from the ball's place and the trial's numbers.
using PilePlace = std::function<Eigen::Vector2d(const Eigen::Vector2d& ball, int trial, std::mt19937_64& random)>;

//! Seeded trials of a touch of a 3 cm ball beside a pile 10-11 cm tall placed by `pile_at`:
//! each touch succeeds and strikes nothing but the ball. `first` may check each scene.
void TouchBesideAPile(std::uint64_t seed, int trials, const PilePlace& pile_at,
                      const std::function<void(const ArmModel&, const Standing& pile, const Eigen::Vector3d& top)>& first = {}) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < trials; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    Plant plant(ReadyConfig(trial + 1));
    const Eigen::Vector2d at(-0.22 + 0.1 * unit(random), -0.15 + 0.3 * unit(random));
    const Pile pile = MakePile(pile_at(at, trial, random), random, 0.05);
    const PlantObjectIndex ball = plant.AddObject(Token(true, 0.03, at));
    AddPile(plant, pile);
    const Eigen::Vector3d top(at.x(), at.y(), 0.03);
    if (first) first(plant.config().arm, pile.believed, top);
    ArmController controller(plant.config().arm, plant.sensors());
    Skills skills(controller);
    skills.KnowSurroundings({pile.believed, Standing{{at, {0.03, 0.03}}, 0.03}});
    const PlantTruth truth(plant);
    const ProcedureOutcome touch = RunProcedure(plant, *skills.Touch(top));
    EXPECT_TRUE(touch.ok()) << touch.reason;
    for (const std::string& strike : StrikesBesides(truth, ball)) ADD_FAILURE() << strike;
  }
}

TEST(TallNeighboursTest, ATouchBesideAPileTurnsTheHeadClearOfItsTop) {
  // A pile 9-9.6 cm from the ball, within 10° of W's y: the head's bottom, a finger's length
  // over the ball's top, is lower than the pile's top, and the head closing along y (as the
  // arm starts) would meet it.
  TouchBesideAPile(61, 4, [](const Eigen::Vector2d& ball, int trial, std::mt19937_64& random) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double heading = (trial % 2 == 0 ? 0.5 : -0.5) * M_PI + (20.0 * unit(random) - 10.0) * M_PI / 180.0;
    const double apart = 0.09 + 0.006 * unit(random);
    return Eigen::Vector2d(ball + apart * Eigen::Vector2d(std::cos(heading), std::sin(heading)));
  });
}

TEST(TallNeighboursTest, ATouchOfABallHemmedInByAPileLeansItsHeadAwayFromIt) {
  // A pile 7-8 cm from the ball, all round: the head, 10 cm across at its narrowest, cannot
  // come straight down beside it whichever way it turns.
  const auto hemmed_in = [](const ArmModel& arm, const Standing& pile, const Eigen::Vector3d& top) {
    for (int turn = 0; turn < 12; ++turn) {
      const double a = turn * M_PI / 12.0;
      const HandPose straight_down{top, -Eigen::Vector3d::UnitZ(), {std::cos(a), std::sin(a), 0.0}};
      ASSERT_LT(HandRoom(arm, straight_down, std::span(&pile, 1)), 0.0) << "the head fits straight down";
    }
  };
  TouchBesideAPile(
      73, 4,
      [](const Eigen::Vector2d& ball, int, std::mt19937_64& random) {
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        const double heading = 2.0 * M_PI * unit(random), apart = 0.07 + 0.01 * unit(random);
        return Eigen::Vector2d(ball + apart * Eigen::Vector2d(std::cos(heading), std::sin(heading)));
      },
      hemmed_in);
}

TEST(TallNeighboursTest, AGraspBesideAPileClosesTheWayThatKeepsTheHeadOffItsTop) {
  // Seeded: a 3-4 cm token with a pile centred 8.75-9.25 cm off it along y, its face 6 to 7 cm
  // off. The fingers have room closing along y, where a grasp closes by choice, but the head
  // is 14 cm wide that way.
  std::mt19937_64 random(67);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 3; ++trial) {
    Plant plant(ReadyConfig(trial + 1));
    const Eigen::Vector2d at(-0.22 + 0.1 * unit(random), -0.15 + 0.3 * unit(random));
    const double size = 0.03 + 0.01 * unit(random), side = trial % 2 == 0 ? 1.0 : -1.0;
    const Pile pile = MakePile(at + Eigen::Vector2d(0.0, side * (0.0875 + 0.005 * unit(random))), random);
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
