// SimRip tests — planning grounded actions into /v1/commands bodies: one gripper, a look
// before reaching for what the camera has not just seen, placements as the server names them.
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

TEST(PlannerTest, EveryPlacementIsTheServersOwnAndNamesItsObjects) {
  const std::pair<PutRelation, std::string> fields[] = {
      {PutRelation::kOn, "on"},           {PutRelation::kNextTo, "next_to"},     {PutRelation::kBehind, "behind"},
      {PutRelation::kInFrontOf, "in_front_of"}, {PutRelation::kLeftOf, "left_of"}, {PutRelation::kRightOf, "right_of"},
      {PutRelation::kAwayFrom, "away_from"}, {PutRelation::kOtherSideOf, "other_side_of"}};
  for (const auto& [put, field] : fields) {
    const auto steps = PlanSteps({Do(Action::Verb::kPut, {"o2"}, {"o1"}, put)}, Table());
    ASSERT_TRUE(steps.has_value()) << field;
    EXPECT_EQ(Actions(*steps), (std::vector<std::string>{"grasp o2", "lift o2", "put o2"})) << field;
    EXPECT_EQ(steps->back().command[field], "o1") << field;
    EXPECT_EQ(steps->back().command.size(), 3u) << field << ": action, object and the placement, no viewer";
  }
  const auto between = PlanSteps({Do(Action::Verb::kPut, {"o2"}, {"o1", "o3"}, PutRelation::kBetween)}, Table());
  ASSERT_TRUE(between.has_value());
  EXPECT_EQ(between->back().command["between"], json::array({"o1", "o3"}));
  // Not seen the user: the robot takes its own view, as /v1/commands does.
  PlanningScene unseen = Table();
  unseen.speaker.reset();
  EXPECT_TRUE(PlanSteps({Do(Action::Verb::kPut, {"o2"}, {"o1"}, PutRelation::kBehind)}, unseen).has_value());
}

TEST(PlannerTest, UnderSetsTheTopAsidePutsTheObjectInItsPlaceAndTheTopBackOnIt) {
  const auto steps = PlanSteps({Do(Action::Verb::kPut, {"o2"}, {"o1"}, PutRelation::kUnder)}, Table());
  ASSERT_TRUE(steps.has_value());
  EXPECT_EQ(Actions(*steps), (std::vector<std::string>{"grasp o1", "lift o1", "put o1", "look_at o2", "grasp o2", "lift o2",
                                                       "put o2", "look_at o1", "grasp o1", "lift o1", "put o1"}));
  EXPECT_EQ((*steps)[2].command["away_from"], "o2") << "set aside, clear of what goes under it";
  EXPECT_EQ((*steps)[6].command["place"], json::array({-0.2, 0.0, 0.0})) << "where o1 stood";
  EXPECT_EQ((*steps)[10].command["on"], "o2");
  // Holding the one to go under: it is put down first, where it was taken.
  PlanningScene holding = Table();
  holding.held = "o2";
  const auto held = PlanSteps({Do(Action::Verb::kPut, {"o2"}, {"o1"}, PutRelation::kUnder)}, holding);
  ASSERT_TRUE(held.has_value());
  EXPECT_EQ(Actions(*held).front(), "put ");
  // A ball under a block would not hold it up.
  PlanningScene balls = Table();
  balls.objects[1].shape = "ball";
  const auto refused = PlanSteps({Do(Action::Verb::kPut, {"o2"}, {"o1"}, PutRelation::kUnder)}, balls);
  ASSERT_FALSE(refused.has_value());
  EXPECT_EQ(refused.error(), "I cannot put o2 under o1: o2 is a ball, and nothing stays on top of a ball.");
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
