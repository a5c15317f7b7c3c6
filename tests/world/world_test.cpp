#include "world/world.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "tests/world/run_scenario.hpp"

namespace simrip {
namespace {

std::vector<Event> OfType(const std::vector<Event>& events, EventType type) {
  std::vector<Event> chosen;
  std::copy_if(events.begin(), events.end(), std::back_inserter(chosen),
               [type](const Event& e) { return e.type == type; });
  return chosen;
}

WorldState Decoded(const Bytes& bytes) { return DecodeState(bytes).value(); }

TEST(WorldTest, SameScenarioAndSeedGiveTheSameEpisode) {
  const auto a = testing::RunScenario("bounce", 11, 400);
  const auto b = testing::RunScenario("bounce", 11, 400);
  EXPECT_EQ(a.states, b.states);
  EXPECT_EQ(a.events, b.events);
}

TEST(WorldTest, AnotherSeedGivesAnotherEpisode) {
  const auto a = testing::RunScenario("bounce", 11, 50);
  const auto b = testing::RunScenario("bounce", 12, 50);
  EXPECT_NE(a.states.back(), b.states.back());
}

TEST(WorldTest, BallsRollCollideAndComeToRest) {
  const auto run = testing::RunScenario("bounce", 5, 1000);
  EXPECT_EQ(OfType(run.events, EventType::kAppeared).size(), 6u);
  EXPECT_FALSE(OfType(run.events, EventType::kCollided).empty());
  const WorldState end = Decoded(run.states.back());
  for (const ObjectState& ball : end.objects) {
    const auto& v = ball.body.linear_velocity;
    EXPECT_LT(std::hypot(v[0], v[1], v[2]), 0.01) << FormatObjectId(ball.id);
    EXPECT_FALSE(ball.moving);
  }
  EXPECT_EQ(OfType(run.events, EventType::kStartedMoving).size(),
            OfType(run.events, EventType::kStoppedMoving).size());
}

TEST(WorldTest, ObjectsRestOnTheTable) {
  const auto run = testing::RunScenario("leave_return", 1, 40);
  const WorldState state = Decoded(run.states.back());
  const ObjectState* ball = state.Find(2);
  ASSERT_NE(ball, nullptr);
  EXPECT_NEAR(ball->body.position[2], ball->properties.radius, 2e-3);
  const ObjectState* block = state.Find(3);
  ASSERT_NE(block, nullptr);
  EXPECT_NEAR(block->body.position[2], block->properties.size[2] / 2.0, 2e-3);
}

TEST(WorldTest, AnObjectOutOfViewKeepsMovingAndReturns) {
  const auto run = testing::RunScenario("leave_return", 1, 900);
  const auto left = OfType(run.events, EventType::kLeftView);
  const auto entered = OfType(run.events, EventType::kEnteredView);
  ASSERT_EQ(left.size(), 1u);
  ASSERT_EQ(entered.size(), 1u);
  EXPECT_EQ(left[0].object, 1u);
  EXPECT_EQ(left[0].tick, 150);
  EXPECT_EQ(entered[0].tick, 600);
  // While unseen, the model kept simulating it: it moved on from where it was last seen.
  const WorldState at_leave = Decoded(run.states[150]);
  const WorldState later = Decoded(run.states[300]);
  EXPECT_EQ(later.Find(1)->status, ObjectStatus::kOutOfView);
  EXPECT_GT(later.Find(1)->body.position[1], at_leave.Find(1)->body.position[1] + 0.05);
  EXPECT_EQ(later.Find(1)->last_seen, 50);
  EXPECT_EQ(Decoded(run.states[700]).Find(1)->status, ObjectStatus::kVisible);
}

TEST(WorldTest, BriefOcclusionKeepsTheObject) {
  const auto run = testing::RunScenario("leave_return", 1, 400);
  const auto occluded = OfType(run.events, EventType::kOccluded);
  ASSERT_EQ(occluded.size(), 1u);
  EXPECT_EQ(occluded[0].object, 3u);
  EXPECT_EQ(Decoded(run.states[320]).Find(3)->status, ObjectStatus::kOccluded);
  EXPECT_EQ(Decoded(run.states[370]).Find(3)->status, ObjectStatus::kVisible);
}

TEST(WorldTest, RemovedObjectsAreGoneButRemembered) {
  World world{WorldModel{}};
  std::vector<Event> events;
  TickInput appear;
  Observation ball;
  ball.kind = ObservationKind::kAppear;
  ball.properties = {Shape::kBall, 0.03, {}, {"red", {200, 0, 0}}, 0.1};
  ball.position = Vec3{0.1, 0.0, 0.03};
  Observation other = ball;
  other.position = Vec3{-0.2, 0.1, 0.03};
  appear.observations = {ball, other};
  world.Step(appear, events);
  TickInput remove;
  Observation gone;
  gone.kind = ObservationKind::kRemove;
  gone.object = 1;
  Observation stray;  // an update naming no object is ignored
  stray.object = 77;
  stray.position = Vec3{};
  remove.observations = {gone, stray};
  world.Step(remove, events);
  world.Step(TickInput{}, events);
  const WorldState state = world.Save();
  ASSERT_EQ(state.objects.size(), 2u);
  EXPECT_EQ(state.objects[0].status, ObjectStatus::kGone);
  EXPECT_NEAR(state.objects[0].body.position[0], 0.1, 1e-3);
  EXPECT_EQ(state.next_id, 3u);
  EXPECT_EQ(OfType(events, EventType::kDisappeared).size(), 1u);
}

//! o1 and o2, two blue 5 cm blocks on the robot's left and right, for the robot's acts.
TickInput TwoBlocksAppear() {
  Observation block;
  block.kind = ObservationKind::kAppear;
  block.properties = {Shape::kBlock, 0.0, {0.05, 0.05, 0.05}, {"blue", {40, 60, 220}}, 0.1};
  block.position = Vec3{-0.15, 0.12, 0.025};
  Observation other = block;
  other.position = Vec3{-0.15, -0.12, 0.025};
  TickInput appear;
  appear.observations = {block, other};
  return appear;
}

TEST(WorldTest, TheRobotsActsBecomeEventsAndAWeighingStaysWithTheObject) {
  World world{WorldModel{}};
  std::vector<Event> events;
  world.Step(TwoBlocksAppear(), events);
  EXPECT_FALSE(world.Save().objects[0].weight.has_value());

  TickInput acted;
  acted.acts = {{RobotActKind::kTouched, 2, 0.0},
                {RobotActKind::kGrasped, 1, 0.0},
                {RobotActKind::kReleased, 1, 0.0},
                {RobotActKind::kWeighed, 1, 0.193},
                {RobotActKind::kTouched, 9, 0.0}};  // an object the model never had: ignored
  world.Step(acted, events);
  world.Step(TickInput{}, events);

  const std::vector<Event> expected{{2, EventType::kTouched, 2, 0},
                                    {2, EventType::kGrasped, 1, 0},
                                    {2, EventType::kReleased, 1, 0},
                                    {2, EventType::kWeighed, 1, 0}};
  std::vector<Event> robot_events;
  std::copy_if(events.begin(), events.end(), std::back_inserter(robot_events), [](const Event& e) {
    return e.type >= EventType::kGrasped && e.type <= EventType::kWeighed;
  });
  EXPECT_EQ(robot_events, expected);
  const WorldState state = world.Save();
  EXPECT_FALSE(state.held.has_value()) << "grasped, then released in the same tick";
  ASSERT_TRUE(state.objects[0].weight.has_value());
  EXPECT_EQ(*state.objects[0].weight, 0.193);
  EXPECT_FALSE(state.objects[1].weight.has_value());
  // The weight is state: a world restored from the snapshot carries it on.
  World restored(WorldModel{}, state);
  restored.Step(TickInput{}, events);
  EXPECT_EQ(restored.Save().objects[0].weight, 0.193);
}

TEST(WorldTest, TheHeldObjectIsTheLastGraspedUntilItIsReleased) {
  World world(WorldModel{});
  std::vector<Event> events;
  world.Step(TwoBlocksAppear(), events);
  EXPECT_FALSE(world.Save().held.has_value());
  const auto act = [&](RobotActKind kind, ObjectId id) {
    TickInput input;
    input.acts = {{kind, id, 0.0}};
    world.Step(input, events);
    return world.Save().held;
  };
  EXPECT_EQ(act(RobotActKind::kGrasped, 2), 2u);
  EXPECT_EQ(world.Save().held, 2u) << "still held a tick later";
  EXPECT_EQ(act(RobotActKind::kTouched, 1), 2u) << "touching another does not let go";
  EXPECT_EQ(act(RobotActKind::kReleased, 1), 2u) << "releasing what is not held changes nothing";
  // What is held is state: a restored world holds it too, and lets go of it on release.
  World restored(WorldModel{}, world.Save());
  EXPECT_EQ(restored.Save().held, 2u);
  TickInput release;
  release.acts = {{RobotActKind::kReleased, 2, 0.0}};
  restored.Step(release, events);
  EXPECT_FALSE(restored.Save().held.has_value());
}

TEST(WorldTest, AnObjectTheUsersHandMovesIsMovedByUserOncePerCarry) {
  World world(WorldModel{});
  std::vector<Event> events;
  world.Step(TwoBlocksAppear(), events);
  const auto observe = [&](ObjectId id, bool by_hand, std::optional<Vec3> velocity) {
    Observation seen;
    seen.kind = ObservationKind::kUpdate;
    seen.object = id;
    seen.velocity = velocity;
    seen.by_hand = by_hand;
    TickInput input;
    input.observations = {seen};
    world.Step(input, events);
  };
  const auto moved_by_user = [&] {
    std::vector<Event> moved;
    std::copy_if(events.begin(), events.end(), std::back_inserter(moved),
                 [](const Event& e) { return e.type == EventType::kMovedByUser; });
    return moved;
  };
  observe(2, false, Vec3{0.2, 0.0, 0.0});  // rolling by itself: not the user's doing
  EXPECT_TRUE(moved_by_user().empty());
  observe(1, true, std::nullopt);  // a hand on it that moves nothing
  EXPECT_TRUE(moved_by_user().empty());
  observe(1, true, Vec3{0.15, 0.0, 0.0});
  observe(1, true, Vec3{0.15, 0.0, 0.0});  // the same carry
  ASSERT_EQ(moved_by_user().size(), 1u);
  EXPECT_EQ(moved_by_user()[0].object, 1u);
  EXPECT_EQ(moved_by_user()[0].tick, 4);
  EXPECT_TRUE(world.Save().objects[0].carried);
  // It comes to rest; the next carry is a move of its own.
  observe(1, false, Vec3{0.0, 0.0, 0.0});
  for (int i = 0; i < 5; ++i) world.Step(TickInput{}, events);
  EXPECT_FALSE(world.Save().objects[0].carried);
  observe(1, true, Vec3{0.0, 0.15, 0.0});
  EXPECT_EQ(moved_by_user().size(), 2u);
}

TEST(WorldTest, TheUserMovingIsNoticed) {
  const WorldModel model;
  const auto run = testing::RunScenario("reference", 1, 6100, model);
  const auto moved = OfType(run.events, EventType::kUserMoved);
  ASSERT_FALSE(moved.empty());
  EXPECT_EQ(moved.front().tick, 6000);  // the scripted seat change after one minute
}

TEST(WorldTest, TheArmSelfImageFollowsTheJoints) {
  const auto run = testing::RunScenario("reference", 1, 10);
  const WorldState state = Decoded(run.states.back());
  ASSERT_TRUE(state.robot.has_value());
  EXPECT_EQ(*state.robot, *run.inputs.back().robot);
}

}  // namespace
}  // namespace simrip

namespace simrip {
namespace {

// o1 rests at the table's centre; o2 is rolled into it after o1 has had time to fall asleep.
TickInput SleeperHit(Tick tick) {
  TickInput input;
  if (tick == 1) {
    input.observations.push_back(testing::Appear(Shape::kBall, {0.0, 0.0, 0.03}));
    input.observations.push_back(testing::Appear(Shape::kBall, {-0.3, 0.0, 0.03}));
  }
  if (tick == 100) {
    Observation push;
    push.object = 2;
    push.velocity = Vec3{0.5, 0.0, 0.0};
    input.observations.push_back(push);
  }
  return input;
}

TEST(WorldSleepTest, ObjectsAtRestSleepAndAreWokenByWhatHitsThem) {
  World world{WorldModel{}};
  std::vector<Event> events;
  for (Tick tick = 1; tick <= 90; ++tick) world.Step(SleeperHit(tick), events);
  WorldState state = world.Save();
  EXPECT_TRUE(state.Find(1)->asleep);
  EXPECT_EQ(state.Find(1)->body.linear_velocity, (Vec3{0.0, 0.0, 0.0}));
  for (Tick tick = 91; tick <= 101; ++tick) world.Step(SleeperHit(tick), events);
  EXPECT_FALSE(world.Save().Find(2)->asleep);  // seen moving: woken
  for (Tick tick = 102; tick <= 250; ++tick) world.Step(SleeperHit(tick), events);
  state = world.Save();
  EXPECT_GT(state.Find(1)->body.position[0], 0.05);  // the sleeper was knocked on
  EXPECT_TRUE(std::any_of(events.begin(), events.end(), [](const Event& e) {
    return e.type == EventType::kCollided && e.object == 1 && e.other == 2;
  }));
}

//! A block and a ball set down pressed a millimetre into each other's side, of seeded sizes,
//! masses and bearing: they push apart, come to rest touching, and must then lie still.
TickInput PressedTogether(std::mt19937_64& random) {
  std::uniform_real_distribution<double> size(0.03, 0.06), mass(0.02, 0.5), bearing(0.0, 2.0 * std::numbers::pi);
  Observation block;
  block.kind = ObservationKind::kAppear;
  const double edge = size(random);
  block.properties = {Shape::kBlock, 0.0, {edge, edge, edge}, {"blue", {40, 60, 220}}, mass(random)};
  block.position = Vec3{-0.1, 0.1, edge / 2.0};
  Observation ball = block;
  const double radius = size(random) / 2.0;
  ball.properties = {Shape::kBall, radius, {}, {"red", {200, 0, 0}}, mass(random)};
  // Along a face's normal, so the ball meets the face and not an edge.
  const double angle = std::floor(bearing(random) / (std::numbers::pi / 2.0)) * (std::numbers::pi / 2.0);
  const double apart = edge / 2.0 + radius - 0.001;
  ball.position = Vec3{-0.1 + apart * std::cos(angle), 0.1 + apart * std::sin(angle), radius};
  TickInput input;
  input.observations = {block, ball};
  return input;
}

TEST(WorldSleepTest, TokensAtRestSideBySideSleepTogetherAndStayStill) {
  // A sleeper beside an awake token was woken by the solver without its contact with the
  // table, fell a step, was thrown back up, and woke the other: a started and a stopped motion
  // every quarter second for ever.
  std::mt19937_64 random(17);
  for (int trial = 0; trial < 12; ++trial) {
    World world{WorldModel{}};
    std::vector<Event> events;
    world.Step(PressedTogether(random), events);
    for (int tick = 0; tick < 200; ++tick) world.Step({}, events);  // pushing apart and settling: 2 s
    events.clear();
    for (int tick = 0; tick < 500; ++tick) world.Step({}, events);
    EXPECT_TRUE(OfType(events, EventType::kStartedMoving).empty()) << "trial " << trial;
    const WorldState later = world.Save();
    EXPECT_TRUE(later.Find(1)->asleep && later.Find(2)->asleep) << "trial " << trial;
  }
}

//! Blocks of `edges`, each set on the one before, a few millimetres off its centre.
TickInput Pile(const std::vector<double>& edges) {
  TickInput input;
  double bottom = 0.0;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    Observation block;
    block.kind = ObservationKind::kAppear;
    block.properties.shape = Shape::kBlock;
    block.properties.size = {edges[i], edges[i], edges[i]};
    const double off = 0.003 * static_cast<double>(i);
    block.position = Vec3{-0.2 + off, -0.15 - off, bottom + edges[i] / 2.0 + 0.0005};
    bottom += edges[i];
    input.observations.push_back(block);
  }
  return input;
}

TEST(WorldSleepTest, APileSettlesAndSleepsWithoutMovingAgain) {
  // With QuickStep alone the upper blocks rocked by millimetres a second for ever: a started
  // and a stopped motion every few ticks, never asleep.
  for (const auto& edges : std::vector<std::vector<double>>{{0.056, 0.056}, {0.056, 0.05, 0.04}, {0.03, 0.06}}) {
    World world{WorldModel{}};
    std::vector<Event> events;
    world.Step(Pile(edges), events);
    for (int tick = 0; tick < 200; ++tick) world.Step({}, events);  // settling, and falling asleep: 2 s
    const WorldState settled = world.Save();
    events.clear();
    for (int tick = 0; tick < 500; ++tick) world.Step({}, events);
    const WorldState later = world.Save();
    EXPECT_TRUE(OfType(events, EventType::kStartedMoving).empty()) << edges.size() << " blocks";
    for (std::size_t i = 0; i < edges.size(); ++i) {
      const ObjectState& block = *later.Find(static_cast<ObjectId>(i + 1));
      EXPECT_TRUE(block.asleep) << "block " << i + 1 << " of " << edges.size();
      const auto& then = settled.Find(static_cast<ObjectId>(i + 1))->body.position;
      EXPECT_LT(std::hypot(block.body.position[0] - then[0], block.body.position[1] - then[1],
                           block.body.position[2] - then[2]), 1e-3);
    }
  }
}

TEST(WorldSleepTest, EpisodesOfQuickStepsAloneKeepTheirRockingPiles) {
  // A model of the format before exact steps (exact_step_on_contact false) re-simulates as it
  // was recorded: QuickStep alone, under which the pile never comes to rest.
  WorldModel model;
  model.exact_step_on_contact = false;
  World world{model};
  std::vector<Event> events;
  world.Step(Pile({0.056, 0.056}), events);
  for (int tick = 0; tick < 200; ++tick) world.Step({}, events);
  events.clear();
  for (int tick = 0; tick < 500; ++tick) world.Step({}, events);
  EXPECT_GT(OfType(events, EventType::kStartedMoving).size(), 10u);
}

}  // namespace
}  // namespace simrip
