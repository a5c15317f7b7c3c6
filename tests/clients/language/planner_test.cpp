// SimRip tests — planning grounded actions into /v1/commands bodies: one gripper, a look
// before reaching for what the camera has not just seen, place points in the speaker's view.
#include "clients/language/planner.hpp"

#include <gtest/gtest.h>

namespace simrip::language {
namespace {

using nlohmann::json;

ObjectRecord Token(const std::string& id, Point position, const std::string& status = "visible") {
  ObjectRecord o;
  o.id = id;
  o.shape = "block";
  o.colour_name = "blue";
  o.size = {0.04, 0.04, 0.04};
  o.position = position;
  o.status = status;
  return o;
}

//! The user at (0.75, 0.5) looking at the table's centre.
PlanningScene Table() {
  PlanningScene scene;
  scene.objects = {Token("o1", {-0.2, 0.0, 0.02}), Token("o2", {-0.1, 0.1, 0.02}), Token("o3", {-0.2, -0.1, 0.02}, "out_of_view")};
  ViewFrame user;
  user.origin = {0.75, 0.5, 0.35};
  const double n = std::hypot(0.75, 0.5);
  user.forward = {-0.75 / n, -0.5 / n, 0.0};
  user.left = {0.5 / n, -0.75 / n, 0.0};
  scene.speaker = user;
  return scene;
}

GroundedAction Do(Action::Verb verb, std::vector<std::string> objects, std::vector<std::string> destination = {},
                  PutRelation put = PutRelation::kNextTo) {
  GroundedAction a;
  a.action.verb = verb;
  a.action.put = put;
  a.objects = std::move(objects);
  a.destination = std::move(destination);
  return a;
}

std::vector<std::string> Actions(const std::vector<PlanStep>& steps) {
  std::vector<std::string> names;
  for (const PlanStep& s : steps) names.push_back(s.command["action"].get<std::string>() + " " + s.command.value("object", ""));
  return names;
}

TEST(PlannerTest, OneGripperPutsDownWhatItHoldsBeforeTakingTheNext) {
  const auto steps = PlanSteps({Do(Action::Verb::kPickUp, {"o1", "o2"})}, Table());
  ASSERT_TRUE(steps.has_value());
  EXPECT_EQ(Actions(*steps), (std::vector<std::string>{"grasp o1", "lift o1", "put ", "look_at o2", "grasp o2", "lift o2"}));
  EXPECT_TRUE((*steps)[3].optional) << "the look is a refresh, not part of what was asked";
  EXPECT_EQ((*steps)[2].command["place"], json::array({-0.2, 0.0, 0.0})) << "put back where it was taken";
}

TEST(PlannerTest, ItLooksBeforeReachingForWhatItHasNotJustSeen) {
  const auto steps = PlanSteps({Do(Action::Verb::kTouch, {"o3"})}, Table());
  ASSERT_TRUE(steps.has_value());
  EXPECT_EQ(Actions(*steps), (std::vector<std::string>{"look_at o3", "touch o3"}));
  const auto seen = PlanSteps({Do(Action::Verb::kTouch, {"o1"})}, Table());
  EXPECT_EQ(Actions(*seen), (std::vector<std::string>{"touch o1"}));
}

TEST(PlannerTest, WeighingFreesTheGripperFirst) {
  PlanningScene scene = Table();
  scene.held = "o2";
  const auto steps = PlanSteps({Do(Action::Verb::kWeigh, {"o1"})}, scene);
  ASSERT_TRUE(steps.has_value());
  EXPECT_EQ(Actions(*steps), (std::vector<std::string>{"put ", "look_at o1", "weigh o1"}));
}

TEST(PlannerTest, DroppingWhatIsNotHeldIsRefusedAndNothingIsPlanned) {
  const auto steps = PlanSteps({Do(Action::Verb::kTouch, {"o1"}), Do(Action::Verb::kDrop, {"o2"})}, Table());
  ASSERT_FALSE(steps.has_value());
  EXPECT_NE(steps.error().find("not holding o2"), std::string::npos);
  EXPECT_FALSE(PlanSteps({Do(Action::Verb::kDrop, {})}, Table()).has_value());
  PlanningScene holding = Table();
  holding.held = "o2";
  const auto dropped = PlanSteps({Do(Action::Verb::kDrop, {})}, holding);
  ASSERT_TRUE(dropped.has_value());
  EXPECT_EQ(Actions(*dropped), (std::vector<std::string>{"release o2"}));
}

TEST(PlannerTest, BehindAndInFrontAreAlongTheSpeakersGaze) {
  const PlanningScene scene = Table();
  const auto along = [&](PutRelation put) {
    const auto steps = PlanSteps({Do(Action::Verb::kPut, {"o2"}, {"o1"}, put)}, scene);
    EXPECT_TRUE(steps.has_value());
    const json place = steps->back().command["place"];
    const double dx = place[0].get<double>() - (-0.2), dy = place[1].get<double>() - 0.0;
    return std::pair{dx * scene.speaker->forward[0] + dy * scene.speaker->forward[1],
                     dx * scene.speaker->left[0] + dy * scene.speaker->left[1]};
  };
  EXPECT_GT(along(PutRelation::kBehind).first, 0.05);
  EXPECT_LT(along(PutRelation::kInFrontOf).first, -0.05);
  EXPECT_GT(along(PutRelation::kLeftOf).second, 0.05);
  EXPECT_LT(along(PutRelation::kRightOf).second, -0.05);
}

TEST(PlannerTest, OnAndNextToAreTheServersOwnPlacements) {
  const auto on = PlanSteps({Do(Action::Verb::kPut, {"o2"}, {"o1"}, PutRelation::kOn)}, Table());
  ASSERT_TRUE(on.has_value());
  EXPECT_EQ(on->back().command["on"], "o1");
  const auto beside = PlanSteps({Do(Action::Verb::kPut, {"o2"}, {"o1"}, PutRelation::kNextTo)}, Table());
  EXPECT_EQ(beside->back().command["next_to"], "o1");
}

TEST(PlannerTest, GiveMeCarriesItTowardTheUserAsFarAsTheArmReaches) {
  const auto steps = PlanSteps({Do(Action::Verb::kGiveMe, {"o1"})}, Table());
  ASSERT_TRUE(steps.has_value());
  const json place = steps->back().command["place"];
  EXPECT_DOUBLE_EQ(place[0].get<double>(), 0.18);
  // On the line from o1 (-0.2, 0) to the head (0.75, 0.5): y = 0.5 * 0.38 / 0.95.
  EXPECT_NEAR(place[1].get<double>(), 0.5 * 0.38 / 0.95, 1e-9);
  PlanningScene unseen = Table();
  unseen.speaker.reset();
  EXPECT_FALSE(PlanSteps({Do(Action::Verb::kGiveMe, {"o1"})}, unseen).has_value());
}

TEST(PlannerTest, MannerGoesOnEveryCommandOfTheAction) {
  GroundedAction slow = Do(Action::Verb::kPickUp, {"o1"});
  slow.action.manner = Manner::kSlowly;
  const auto steps = PlanSteps({slow}, Table());
  ASSERT_TRUE(steps.has_value());
  for (const PlanStep& s : *steps) EXPECT_EQ(s.command["manner"], "slow");
  EXPECT_FALSE(PlanSteps({Do(Action::Verb::kPickUp, {"o1"})}, Table())->front().command.contains("manner"));
}

}  // namespace
}  // namespace simrip::language
