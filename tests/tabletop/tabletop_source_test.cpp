// SimRip — the robot waiting for the user's hand: what perception sees of the hand reaches
// the robot's procedures through the tabletop source, and a weigh whose way the hand hovers
// over waits for it to go instead of striking it. The truth's contacts judge.
#include "tabletop/tabletop_source.hpp"

#include <gtest/gtest.h>

#include "plant/scenarios/layout.hpp"
#include "plant/scenarios/tabletop_scenarios.hpp"
#include "world/world.hpp"

namespace simrip {
namespace {

//! A 4 cm block with the user's hand held over it from `hover_at` for `seconds`, and the
//! robot weighing the block from 1.5 s on: the hand comes first, and the weigh's way down to
//! the block runs through it.
Scene HandOverTheBlock(const Eigen::Vector2d& block, double hover_at, double seconds) {
  Scene scene;
  scene.name = "hand_over_the_block";
  scene.seconds = 30.0;
  scene.look_at = Eigen::Vector3d(block.x(), block.y(), 0.0);
  SceneObject object;
  object.name = "block";
  object.size = Eigen::Vector3d(0.04, 0.04, 0.04);
  object.colour = TokenColour("red");
  object.mass = 0.2;
  object.position = block;
  scene.objects.push_back(object);
  SceneAction hover;
  hover.kind = SceneAction::Kind::kHover;
  hover.at = hover_at;
  hover.seconds = seconds;
  hover.point = Eigen::Vector3d(block.x(), block.y(), 0.13);
  scene.actions.push_back(hover);
  SceneAction weigh;
  weigh.kind = SceneAction::Kind::kWeigh;
  weigh.at = 1.5;
  weigh.object = "block";
  scene.actions.push_back(weigh);
  return scene;
}

//! The plant's steps in which the robot touched the user's hand.
std::size_t StepsOnTheHand(const Plant& plant) { return PlantTruth(plant).user_touches().size(); }

TEST(TabletopSourceHandTest, ARobotBlindToTheHandStrikesItOnTheWayToTheBlock) {
  // The scene run by the plant alone: its robot hears nothing from the camera.
  auto scenario = MakeSceneScenario(HandOverTheBlock({-0.05, 0.1}, 0.2, 6.0), 4);
  scenario->RunUntil(12.0);
  const std::vector<UserTouch>& touches = PlantTruth(scenario->plant()).user_touches();
  ASSERT_FALSE(touches.empty()) << "the scene does not put the hand in the weigh's way";
  // The hand held still: the robot came down on it.
  EXPECT_GT(touches.front().robot_speed, touches.front().hand_speed);
}

TEST(TabletopSourceHandTest, ARobotThatSeesTheHandWaitsForItAndWeighsOnceItHasGone) {
  for (const Eigen::Vector2d& block : {Eigen::Vector2d(-0.05, 0.1), Eigen::Vector2d(-0.15, -0.2)}) {
    const WorldModel model{};
    TabletopSource source(MakeSceneScenario(HandOverTheBlock(block, 0.2, 6.0), 4), 4, model, {},
                          TabletopOptions{{}, false});
    World world(model);
    std::vector<Event> events;
    bool waited = false;
    for (Tick tick = 1; tick <= 2500 && source.scenario().robot_log().empty(); ++tick) {
      world.Step(source.InputFor(tick, world), events);
      waited = waited || source.scenario().hand_watch().hand().has_value();
    }
    const auto& log = source.scenario().robot_log();
    ASSERT_EQ(log.size(), 1u) << "at " << block.transpose();
    EXPECT_TRUE(log[0].outcome.ok()) << log[0].outcome.reason;
    EXPECT_NEAR(log[0].outcome.value, 0.2, 0.03);
    EXPECT_TRUE(waited) << "the robot never saw the hand";
    EXPECT_EQ(StepsOnTheHand(source.scenario().plant()), 0u) << "at " << block.transpose();
    // The hand left at 7.5 s (hovering from 1.7 s to 7.7 s): the weigh ended after that.
    EXPECT_GT(log[0].end_step * kControlPeriodSeconds, 7.7);
  }
}

}  // namespace
}  // namespace simrip
