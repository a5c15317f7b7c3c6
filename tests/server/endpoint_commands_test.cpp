// SimRip — POST /v1/commands against the fake episode and a fake robot: what the robot is
// handed (objects as the model believes them), the answers, and every refusal.
#include "server/endpoint_commands.hpp"

#include <iterator>
#include <map>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "tests/server/fake_query_service.hpp"
#include "tests/server/server_test_util.hpp"

namespace simrip {
namespace {

using testing::Body;
using testing::ExpectError;
using testing::FakeQueryService;

//! Records what it is handed and answers as told.
class FakeRobot final : public CommandSink {
 public:
  std::expected<CommandOutcome, CommandRefusal> Run(const RobotCommand& command) override {
    commands.push_back(command);
    return answer;
  }
  bool lock_step() const override { return lock_step_; }
  std::vector<RobotCommand> commands;
  bool lock_step_ = false;
  std::expected<CommandOutcome, CommandRefusal> answer = CommandOutcome{};
};

//! The fake episode plus o3, a green ball the model has lost (gone since t=4).
class WithGoneObject final : public FakeQueryService {
 public:
  QueryResult<ObjectAtTime> ObjectAt(ObjectId id, TimeSpec t) const override {
    if (id != 3) return FakeQueryService::ObjectAt(id, t);
    ObjectAtTime answer{1000, 10.0, {}};
    answer.object.id = 3;
    answer.object.properties.radius = 0.02;
    answer.object.status = ObjectStatus::kGone;
    answer.object.last_seen = 4.0;
    return answer;
  }
};

class CommandsEndpointTest : public ::testing::Test {
 protected:
  Response Post(const std::string& body, const std::string& authorization = "") {
    HandlerOptions options;
    options.commands = &robot_;
    options.token = token_;
    Request request{"POST", "/v1/commands", body};
    request.authorization = authorization;
    return CommandsEndpoint(request, service_, options);
  }

  WithGoneObject service_;
  FakeRobot robot_;
  std::string token_;
};

TEST_F(CommandsEndpointTest, TouchHandsTheRobotTheObjectAsTheModelBelievesItNow) {
  CommandOutcome done;
  done.object = 1;
  done.t_start = 10.2;
  done.t_end = 13.5;
  done.tick = 1350;
  robot_.answer = done;
  const Response response = Post(R"({"action":"touch","object":"o1"})");
  ASSERT_EQ(response.status, 200) << response.body;
  ASSERT_EQ(robot_.commands.size(), 1u);
  const RobotCommand& command = robot_.commands[0];
  EXPECT_EQ(command.action, CommandAction::kTouch);
  ASSERT_TRUE(command.object.has_value());
  EXPECT_EQ(command.object->id, 1u);
  // o1 at the fake's latest tick (t=10): x = 0.1 t; a ball of radius 0.03 is 0.06 across.
  EXPECT_DOUBLE_EQ(command.object->centre[0], 1.0);
  EXPECT_DOUBLE_EQ(command.object->centre[1], 0.2);
  EXPECT_EQ(command.object->size, (Vec3{0.06, 0.06, 0.06}));
  EXPECT_EQ(command.manner, Manner::kNormal) << "no manner is the normal one";
  // The object, then the world around it, both at the latest tick.
  ASSERT_EQ(service_.QueryCalls().size(), 2u);
  EXPECT_TRUE(service_.QueryCalls()[0].t.latest);
  EXPECT_EQ(service_.QueryCalls()[1].method, "WorldAt");
  EXPECT_TRUE(service_.QueryCalls()[1].t.latest);
  const auto body = Body(response);
  EXPECT_EQ(body, nlohmann::json::parse(
                      R"({"action":"touch","manner":"normal","object":"o1","outcome":"succeeded","t_start":10.2,"t_end":13.5,"tick":1350})"));
}

TEST_F(CommandsEndpointTest, EveryActionTakesAMannerWhichReachesTheRobotAndIsEchoed) {
  const std::pair<std::string, Manner> cases[] = {
      {R"({"action":"touch","object":"o1","manner":"slow"})", Manner::kSlow},
      {R"({"action":"look_at","point":[0.1,-0.2,0],"manner":"fast"})", Manner::kFast},
      {R"({"action":"grasp","object":"o1","manner":"normal"})", Manner::kNormal},
      {R"({"action":"lift","manner":"slow"})", Manner::kSlow},
      {R"({"action":"put","place":[0.0,0.1,0.0],"manner":"fast"})", Manner::kFast},
      {R"({"action":"weigh","object":"o2","manner":"slow"})", Manner::kSlow},
      {R"({"action":"point_at","object":"o2","manner":"fast"})", Manner::kFast},
      {R"({"action":"release","manner":"slow"})", Manner::kSlow},
  };
  for (const auto& [request, manner] : cases) {
    const Response response = Post(request);
    ASSERT_EQ(response.status, 200) << request << ": " << response.body;
    EXPECT_EQ(robot_.commands.back().manner, manner) << request;
    EXPECT_EQ(Body(response)["manner"], MannerName(manner)) << request;
  }
  EXPECT_EQ(robot_.commands.size(), std::size(cases));
}

TEST_F(CommandsEndpointTest, WaitTakesItsSecondsAndStopNothingElse) {
  ASSERT_EQ(Post(R"({"action":"wait","seconds":2.5})").status, 200);
  EXPECT_EQ(robot_.commands.back().action, CommandAction::kWait);
  EXPECT_EQ(robot_.commands.back().seconds, 2.5);
  ASSERT_EQ(Post(R"({"action":"stop"})").status, 200);
  EXPECT_EQ(robot_.commands.back().action, CommandAction::kStop);
  EXPECT_FALSE(robot_.commands.back().object);
  ExpectError(Post(R"({"action":"wait"})"), 400, "bad_request", "seconds is required");
  for (const char* seconds : {"0", "-1", "601", "\"2\"", "null"}) {
    ExpectError(Post(std::string(R"({"action":"wait","seconds":)") + seconds + "}"), 400, "bad_request",
                "seconds must be a number of seconds in (0, 600]");
  }
  ExpectError(Post(R"({"action":"stop","object":"o1"})"), 400, "bad_request", "field 'object' is not taken by stop");
  ExpectError(Post(R"({"action":"touch","object":"o1","seconds":1})"), 400, "bad_request", "field 'seconds'");
  EXPECT_EQ(robot_.commands.size(), 2u);
}

TEST_F(CommandsEndpointTest, HealthSaysWhetherTheRobotsClockIsLockStep) {
  HandlerOptions options;
  options.commands = &robot_;
  EXPECT_EQ(Body(Handle(Request{"GET", "/v1/health", ""}, service_, options))["clock"], "real_time");
  robot_.lock_step_ = true;
  EXPECT_EQ(Body(Handle(Request{"GET", "/v1/health", ""}, service_, options))["clock"], "lock_step");
  EXPECT_FALSE(Body(Handle(Request{"GET", "/v1/health", ""}, service_)).contains("clock"));
}

TEST_F(CommandsEndpointTest, AWeighingAnswersItsReadingAndWhetherThatIsHeavy) {
  CommandOutcome done;
  done.object = 2;
  done.weight = Weighing{0.196, 0.004};
  robot_.answer = done;
  const auto body = Body(Post(R"({"action":"weigh","object":"o2"})"));
  EXPECT_EQ(body["weight"], nlohmann::json::parse(R"({"value":0.196,"spread":0.004,"category":"heavy"})"));
  // o2 is a block: its size is its edges.
  EXPECT_EQ(robot_.commands.at(0).object->size, (Vec3{0.04, 0.05, 0.06}));
  done.weight = Weighing{0.101, 0.004};
  robot_.answer = done;
  EXPECT_EQ(Body(Post(R"({"action":"weigh","object":"o2"})"))["weight"]["category"], "light");
}

TEST_F(CommandsEndpointTest, AFailedProcedureIsAnOutcomeWithItsReason) {
  CommandOutcome failed;
  failed.succeeded = false;
  failed.reason = "out of reach (0.120 m too far)";
  failed.object = 1;
  robot_.answer = failed;
  const Response response = Post(R"({"action":"grasp","object":"o1"})");
  ASSERT_EQ(response.status, 200);
  EXPECT_EQ(Body(response)["outcome"], "failed");
  EXPECT_EQ(Body(response)["reason"], "out of reach (0.120 m too far)");
  EXPECT_FALSE(Body(response).contains("weight"));
}

TEST_F(CommandsEndpointTest, PointsPlacesAndReferenceObjectsReachTheRobot) {
  ASSERT_EQ(Post(R"({"action":"look_at","point":[0.1,-0.2,0]})").status, 200);
  ASSERT_EQ(Post(R"({"action":"put","place":[0.0,0.1,0.0]})").status, 200);
  ASSERT_EQ(Post(R"({"action":"put","object":"o1","next_to":"o2"})").status, 200);
  ASSERT_EQ(Post(R"({"action":"lift","height":0.05})").status, 200);
  ASSERT_EQ(Post(R"({"action":"release"})").status, 200);
  ASSERT_EQ(robot_.commands.size(), 5u);
  EXPECT_EQ(robot_.commands[0].point, (Vec3{0.1, -0.2, 0.0}));
  EXPECT_FALSE(robot_.commands[0].object.has_value());
  EXPECT_EQ(robot_.commands[1].placement, Placement::kPlace);
  EXPECT_EQ(robot_.commands[1].point, (Vec3{0.0, 0.1, 0.0}));
  EXPECT_EQ(robot_.commands[2].placement, Placement::kNextTo);
  EXPECT_EQ(robot_.commands[2].object->id, 1u);
  EXPECT_EQ(robot_.commands[2].reference->id, 2u);
  EXPECT_EQ(robot_.commands[3].height, 0.05);
  EXPECT_EQ(robot_.commands[4].action, CommandAction::kRelease);
}

//! A table of the model's: o1 (a ball) with o4 6 cm away, o5 40 cm away, o6 gone beside o1,
//! and o7 in the robot's hand above it; the user's head where `user_head` says.
class CrowdedTable final : public FakeQueryService {
 public:
  QueryResult<WorldView> WorldAt(TimeSpec) const override {
    WorldView world;
    for (ObjectId id : {1u, 4u, 5u, 6u, 7u}) world.objects.push_back(View(id));
    world.robot = RobotView{};
    world.robot->holding = 7;
    world.user_head = user_head;
    return world;
  }
  std::optional<Vec3> user_head;
  QueryResult<ObjectAtTime> ObjectAt(ObjectId id, TimeSpec) const override { return ObjectAtTime{1000, 10.0, View(id)}; }

 private:
  static ObjectView View(ObjectId id) {
    ObjectView view;
    view.id = id;
    view.properties.shape = id == 1 ? Shape::kBall : Shape::kBlock;
    view.properties.radius = 0.02;
    view.properties.size = {0.04, 0.05, 0.03};
    const std::map<ObjectId, Vec3> at = {{1, {-0.2, 0.1, 0.02}},  {4, {-0.2, 0.16, 0.015}}, {5, {-0.2, 0.5, 0.015}},
                                         {6, {-0.15, 0.1, 0.015}}, {7, {-0.2, 0.12, 0.2}}};
    view.position = at.at(id);
    view.status = id == 6 ? ObjectStatus::kGone : ObjectStatus::kVisible;
    return view;
  }
};

TEST(CommandsEndpointNearbyTest, TouchesGraspsAndWeighingsCarryTheObjectsBelievedNearAndPutsEveryObjectOnTheTable) {
  CrowdedTable service;
  FakeRobot robot;
  HandlerOptions options;
  options.commands = &robot;
  const auto post = [&](const std::string& body) { return CommandsEndpoint({"POST", "/v1/commands", body}, service, options); };
  const auto ids = [](const RobotCommand& command) {
    std::vector<ObjectId> found;
    for (const CommandTarget& other : command.nearby) found.push_back(other.id);
    return found;
  };
  ASSERT_EQ(post(R"({"action":"grasp","object":"o1"})").status, 200);
  ASSERT_EQ(post(R"({"action":"weigh","object":"o4"})").status, 200);
  ASSERT_EQ(post(R"({"action":"put","next_to":"o4"})").status, 200);
  ASSERT_EQ(post(R"({"action":"put","place":[-0.2,0.5,0]})").status, 200);
  ASSERT_EQ(post(R"({"action":"touch","object":"o1"})").status, 200);
  ASSERT_EQ(post(R"({"action":"look_at","object":"o1"})").status, 200);
  ASSERT_EQ(robot.commands.size(), 6u);
  // Neither the far one, the gone one, the held one nor the command's own.
  EXPECT_EQ(ids(robot.commands[0]), (std::vector<ObjectId>{4}));
  EXPECT_EQ(robot.commands[0].nearby[0].size, (Vec3{0.04, 0.05, 0.03}));
  EXPECT_EQ(robot.commands[0].nearby[0].centre, (Vec3{-0.2, 0.16, 0.015}));
  EXPECT_EQ(ids(robot.commands[1]), (std::vector<ObjectId>{1}));
  // A put may carry its object far from the reference: every object present but the named and held.
  EXPECT_EQ(ids(robot.commands[2]), (std::vector<ObjectId>{1, 5}));
  EXPECT_EQ(ids(robot.commands[3]), (std::vector<ObjectId>{1, 4, 5}));
  EXPECT_EQ(ids(robot.commands[4]), (std::vector<ObjectId>{4})) << "a touch must not come down on one above";
  EXPECT_TRUE(robot.commands[5].nearby.empty()) << "a look comes down on nothing";
}

TEST(CommandsEndpointPlacementTest, EachPlacementReachesTheRobotWithItsObjectsAndTheHeldOnesShape) {
  CrowdedTable service;
  FakeRobot robot;
  HandlerOptions options;
  options.commands = &robot;
  const auto post = [&](const std::string& body) { return CommandsEndpoint({"POST", "/v1/commands", body}, service, options); };
  const std::map<std::string, Placement> single = {
      {"on", Placement::kOn},           {"next_to", Placement::kNextTo},     {"left_of", Placement::kLeftOf},
      {"right_of", Placement::kRightOf}, {"in_front_of", Placement::kInFrontOf}, {"behind", Placement::kBehind},
      {"away_from", Placement::kAwayFrom}, {"other_side_of", Placement::kOtherSideOf}};
  for (const auto& [field, placement] : single) {
    ASSERT_EQ(post(R"({"action":"put",")" + field + R"(":"o1"})").status, 200) << field;
    const RobotCommand& command = robot.commands.back();
    EXPECT_EQ(command.placement, placement) << field;
    EXPECT_EQ(command.reference->id, 1u) << field;
    EXPECT_TRUE(command.reference->round) << field << ": o1 is a ball";
    ASSERT_TRUE(command.object.has_value()) << field << ": the held object, for its shape";
    EXPECT_EQ(command.object->id, 7u) << field;
    EXPECT_FALSE(command.object->round) << field;
    EXPECT_FALSE(command.viewer.has_value()) << field << ": the user unseen, the robot's view";
  }
  ASSERT_EQ(post(R"({"action":"put","between":["o4","o1"]})").status, 200);
  EXPECT_EQ(robot.commands.back().placement, Placement::kBetween);
  EXPECT_EQ(robot.commands.back().reference->id, 4u);
  EXPECT_EQ(robot.commands.back().second_reference->id, 1u);
  for (ObjectId id : {1u, 4u}) {
    for (const CommandTarget& other : robot.commands.back().nearby) EXPECT_NE(other.id, id) << "a named one is not nearby";
  }
  // Once the user is seen, sided placements take the user's view unless told the robot's.
  service.user_head = Vec3{0.8, 0.1, 0.5};
  ASSERT_EQ(post(R"({"action":"put","behind":"o1"})").status, 200);
  ASSERT_TRUE(robot.commands.back().viewer.has_value());
  EXPECT_TRUE(robot.commands.back().viewer->user);
  EXPECT_EQ(robot.commands.back().viewer->eye, (Vec3{0.8, 0.1, 0.5}));
  ASSERT_EQ(post(R"({"action":"put","left_of":"o1","viewer":"robot"})").status, 200);
  EXPECT_FALSE(robot.commands.back().viewer.has_value());
  ASSERT_EQ(post(R"({"action":"put","next_to":"o1"})").status, 200);
  EXPECT_FALSE(robot.commands.back().viewer.has_value()) << "next to has no sides to take";
}

TEST(CommandsEndpointPlacementTest, MalformedPlacementsAreRefusedBeforeTheRobotMoves) {
  CrowdedTable service;
  FakeRobot robot;
  HandlerOptions options;
  options.commands = &robot;
  const auto post = [&](const std::string& body) { return CommandsEndpoint({"POST", "/v1/commands", body}, service, options); };
  ExpectError(post(R"({"action":"put","between":"o1"})"), 400, "bad_request", "between must be two different");
  ExpectError(post(R"({"action":"put","between":["o1"]})"), 400, "bad_request", "between must be two different");
  ExpectError(post(R"({"action":"put","between":["o1","o1"]})"), 400, "bad_request", "between must be two different");
  ExpectError(post(R"({"action":"put","between":["o1",4]})"), 400, "bad_request", "between must be two different");
  ExpectError(post(R"({"action":"put","between":["o1","o6"]})"), 409, "object_gone");
  ExpectError(post(R"({"action":"put","behind":"o1","viewer":"the cat"})"), 400, "bad_request", "viewer must be");
  ExpectError(post(R"({"action":"put","on":"o1","viewer":"robot"})"), 400, "bad_request", "viewer is taken only by");
  ExpectError(post(R"({"action":"put","behind":"o1","viewer":"user"})"), 409, "user_unseen", "has not seen the user");
  ExpectError(post(R"({"action":"put","on":"o7"})"), 400, "bad_request", "relative to itself");
  ExpectError(post(R"({"action":"put","left_of":"o1","away_from":"o4"})"), 400, "bad_request", "exactly one of place");
  ExpectError(post(R"({"action":"put","under":"o1"})"), 400, "bad_request", "'under'");
  EXPECT_TRUE(robot.commands.empty());
}

TEST_F(CommandsEndpointTest, MalformedBodiesAreRefusedNamingTheField) {
  ExpectError(Post("not json"), 400, "bad_request", "JSON object");
  ExpectError(Post("[1,2]"), 400, "bad_request", "JSON object");
  ExpectError(Post(R"({"object":"o1"})"), 400, "bad_request", "action is required");
  ExpectError(Post(R"({"action":7})"), 400, "bad_request", "action is required");
  ExpectError(Post(R"({"action":"dance","object":"o1"})"), 400, "bad_request", "touch, look_at");
  ExpectError(Post(R"({"action":"touch"})"), 400, "bad_request", "object is required");
  ExpectError(Post(R"({"action":"touch","object":3})"), 400, "bad_request", "object must be an object id");
  ExpectError(Post(R"({"action":"touch","object":"o1","speed":2})"), 400, "bad_request", "'speed'");
  ExpectError(Post(R"({"action":"release","speed":2})"), 400, "bad_request", "it takes action, object, manner");
  ExpectError(Post(R"({"action":"touch","object":"o1","manner":"quickly"})"), 400, "bad_request",
              "manner must be one of slow, normal, fast");
  ExpectError(Post(R"({"action":"release","manner":2})"), 400, "bad_request", "manner must be one of");
  ExpectError(Post(R"({"action":"release","manner":"Slow"})"), 400, "bad_request", "manner must be one of");
  ExpectError(Post(R"({"action":"look_at"})"), 400, "bad_request", "exactly one of object");
  ExpectError(Post(R"({"action":"point_at","object":"o1","point":[0,0,0]})"), 400, "bad_request", "exactly one");
  ExpectError(Post(R"({"action":"look_at","point":[0,0]})"), 400, "bad_request", "point must be [x, y, z]");
  ExpectError(Post(R"({"action":"look_at","point":[0,"a",0]})"), 400, "bad_request", "point must be");
  ExpectError(Post(R"({"action":"put"})"), 400, "bad_request", "exactly one of place");
  ExpectError(Post(R"({"action":"put","on":"o1","next_to":"o2"})"), 400, "bad_request", "exactly one of place");
  ExpectError(Post(R"({"action":"lift","height":-0.1})"), 400, "bad_request", "height");
  ExpectError(Post(R"({"action":"lift","height":2})"), 400, "bad_request", "height");
  EXPECT_TRUE(robot_.commands.empty());
}

TEST_F(CommandsEndpointTest, UnknownAndGoneObjectsAreRefusedBeforeTheRobotMoves) {
  ExpectError(Post(R"({"action":"touch","object":"o9"})"), 404, "unknown_object");
  ExpectError(Post(R"({"action":"touch","object":"o01"})"), 404, "unknown_object", "o7");
  ExpectError(Post(R"({"action":"weigh","object":"o3"})"), 409, "object_gone", "t=4.00");
  ExpectError(Post(R"({"action":"put","next_to":"o3"})"), 409, "object_gone");
  EXPECT_TRUE(robot_.commands.empty());
}

TEST_F(CommandsEndpointTest, TheRobotsRefusalsPassThrough) {
  robot_.answer = std::unexpected(CommandRefusal{409, "robot_busy", "the robot is weighing o2; retry when it is done"});
  ExpectError(Post(R"({"action":"touch","object":"o1"})"), 409, "robot_busy", "weighing o2");
}

TEST_F(CommandsEndpointTest, WithoutARobotThereIsNoSuchEndpoint) {
  const Response response =
      CommandsEndpoint(Request{"POST", "/v1/commands", R"({"action":"touch","object":"o1"})"}, service_, {});
  ExpectError(response, 404, "not_found", "drives no robot");
}

TEST_F(CommandsEndpointTest, WithATokenTheRobotObeysOnlyWhoSendsIt) {
  token_ = "s3cret";
  const Response refused = Post(R"({"action":"touch","object":"o1"})");
  ExpectError(refused, 401, "unauthorized", "POST /v1/commands");
  EXPECT_EQ(testing::Header(refused, "WWW-Authenticate"), "Bearer");
  ExpectError(Post(R"({"action":"touch","object":"o1"})", "Bearer wrong!"), 401, "unauthorized");
  EXPECT_TRUE(robot_.commands.empty());
  EXPECT_EQ(Post(R"({"action":"touch","object":"o1"})", "bearer s3cret").status, 200);
}

}  // namespace
}  // namespace simrip
