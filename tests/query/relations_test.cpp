// SimRip — relations in a viewer's frame on small scenes written here: each relation, the dead
// band, scores and their order, what is left out, and how the user's and the robot's views of
// one scene mirror each other.
#include "query/relations.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace simrip {
namespace {

using Code = QueryError::Code;

const ViewerSpec kTop{ViewerKind::kTop, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0};
const ViewerSpec kUser{ViewerKind::kUser, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0};
const ViewerSpec kRobot{ViewerKind::kRobot, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0};

struct Placed {
  ObjectId id;
  double x;
  double y;
  ObjectStatus status = ObjectStatus::kVisible;
};

//! Objects resting on the table at (x, y); the user seated across from the robot, whose head
//! looks level along +x from behind its end of the table.
WorldView Scene(const std::vector<Placed>& placed) {
  WorldView world;
  world.tick = 150;
  world.t = 1.5;
  for (const Placed& p : placed) {
    ObjectView object;
    object.id = p.id;
    object.position = {p.x, p.y, 0.03};
    object.status = p.status;
    world.objects.push_back(object);
  }
  world.user_head = Vec3{0.75, 0.0, 0.35};
  RobotView robot;
  robot.head_position = {-0.5, 0.0, 0.5};
  world.robot = robot;
  return world;
}

RelationQuery Query(Relation relation, std::optional<ObjectId> ref = std::nullopt,
                    std::optional<RelationRef> ref2 = std::nullopt) {
  return {relation, RelationRef{ref}, ref2};
}

std::vector<ObjectId> Ids(const QueryResult<RelationAnswer>& answer) {
  EXPECT_TRUE(answer) << answer.error().message;
  std::vector<ObjectId> ids;
  if (answer) {
    for (const RelationHit& hit : answer->hits) ids.push_back(hit.id);
  }
  return ids;
}

double ScoreOf(const RelationAnswer& answer, ObjectId id) {
  for (const RelationHit& hit : answer.hits) {
    if (hit.id == id) return hit.score;
  }
  ADD_FAILURE() << "o" << id << " is not in the answer";
  return 0.0;
}

using IdList = std::vector<ObjectId>;

TEST(RelationsTest, NamesRoundTrip) {
  for (Relation relation : {Relation::kLeftOf, Relation::kRightOf, Relation::kInFrontOf, Relation::kBehind,
                            Relation::kNear, Relation::kFar, Relation::kClosestTo, Relation::kBetween}) {
    EXPECT_EQ(ParseRelation(RelationName(relation)), relation);
    EXPECT_NE(kRelationNames.find(RelationName(relation)), std::string_view::npos);
  }
  EXPECT_EQ(RelationName(Relation::kInFrontOf), "in_front_of");
  EXPECT_FALSE(ParseRelation("left"));
  EXPECT_FALSE(ParseRelation("LEFT_OF"));
}

// From above, looking along +x, left is +y.
TEST(RelationsTest, LeftAndRightOfAnObjectFromAbove) {
  const WorldView world = Scene({{1, 0.0, 0.0}, {2, 0.0, 0.2}, {3, 0.0, -0.15}, {4, 0.1, 0.01}, {5, 0.2, 0.05}});
  EXPECT_EQ(Ids(Relate(world, kTop, Query(Relation::kLeftOf, 1))), (IdList{2, 5}));
  EXPECT_EQ(Ids(Relate(world, kTop, Query(Relation::kRightOf, 1))), (IdList{3}));
}

TEST(RelationsTest, OffsetsInsideTheDeadBandAreNeitherLeftNorRight) {
  const WorldView world = Scene({{1, 0.0, 0.0}, {2, 0.3, 0.019}, {3, -0.2, -0.019}, {4, 0.1, 0.021}});
  EXPECT_EQ(Ids(Relate(world, kTop, Query(Relation::kLeftOf, 1))), (IdList{4}));
  EXPECT_EQ(Ids(Relate(world, kTop, Query(Relation::kRightOf, 1))), (IdList{}));
}

TEST(RelationsTest, DirectionalScoresRiseFromZeroAtTheBandsEdge) {
  EXPECT_EQ(MarginScore(Relation::kLeftOf, kDeadBand, kObjectDistances), 0.0);
  EXPECT_EQ(MarginScore(Relation::kLeftOf, -0.3, kObjectDistances), 0.0);
  EXPECT_NEAR(MarginScore(Relation::kBehind, kDeadBand + kDirectionScale, kViewerDistances), 1.0 - std::exp(-1.0), 1e-12);
  EXPECT_GT(MarginScore(Relation::kRightOf, 0.5, kObjectDistances), 0.98);
  EXPECT_LE(MarginScore(Relation::kRightOf, 5.0, kObjectDistances), 1.0);
  EXPECT_LT(MarginScore(Relation::kRightOf, 0.05, kObjectDistances), MarginScore(Relation::kRightOf, 0.06, kObjectDistances));
}

TEST(RelationsTest, AnswersAreOrderedByScoreAndCarryTheirPositionInView) {
  const WorldView world = Scene({{1, 0.0, 0.0}, {2, 0.0, 0.05}, {3, 0.1, 0.4}, {4, -0.1, 0.15}});
  const auto answer = Relate(world, kTop, Query(Relation::kLeftOf, 1));
  EXPECT_EQ(Ids(answer), (IdList{3, 4, 2}));
  for (const RelationHit& hit : answer->hits) {
    EXPECT_GT(hit.score, 0.0);
    EXPECT_LE(hit.score, 1.0);
  }
  EXPECT_NEAR(ScoreOf(*answer, 2), 1.0 - std::exp(-0.03 / kDirectionScale), 1e-9);
  const RelationHit& best = answer->hits.front();
  EXPECT_NEAR(best.p_VO.x(), 0.1, 1e-12);
  EXPECT_NEAR(best.p_VO.y(), 0.4, 1e-12);
  EXPECT_NEAR(best.p_VO.z(), 0.03 - kTopViewerHeight, 1e-12);
  EXPECT_NEAR(best.distance, std::hypot(0.1, 0.4), 1e-12);
}

// The user sits across from the robot: what is left of the ball for one is right of it for
// the other, and "in front of" (the side facing the viewer) swaps too.
TEST(RelationsTest, TheUsersAndTheRobotsViewsMirrorEachOther) {
  const WorldView world = Scene({{1, 0.0, 0.0}, {2, 0.0, 0.2}, {3, 0.0, -0.2}, {4, 0.2, 0.0}, {5, -0.2, 0.0}});
  EXPECT_EQ(Ids(Relate(world, kRobot, Query(Relation::kLeftOf, 1))), (IdList{2}));
  EXPECT_EQ(Ids(Relate(world, kUser, Query(Relation::kLeftOf, 1))), (IdList{3}));
  EXPECT_EQ(Ids(Relate(world, kRobot, Query(Relation::kRightOf, 1))), (IdList{3}));
  EXPECT_EQ(Ids(Relate(world, kUser, Query(Relation::kRightOf, 1))), (IdList{2}));
  EXPECT_EQ(Ids(Relate(world, kUser, Query(Relation::kInFrontOf, 1))), (IdList{4})) << "o4 is between the user and o1";
  EXPECT_EQ(Ids(Relate(world, kUser, Query(Relation::kBehind, 1))), (IdList{5}));
  EXPECT_EQ(Ids(Relate(world, kRobot, Query(Relation::kInFrontOf, 1))), (IdList{5}));
  EXPECT_EQ(Ids(Relate(world, kRobot, Query(Relation::kBehind, 1))), (IdList{4}));
}

TEST(RelationsTest, LeftOfTheViewerIsASignTestInTheViewersFrame) {
  const WorldView world = Scene({{1, 0.0, 0.3}, {2, 0.1, -0.3}, {3, 0.2, 0.005}});
  EXPECT_EQ(Ids(Relate(world, kUser, Query(Relation::kLeftOf))), (IdList{2}));
  EXPECT_EQ(Ids(Relate(world, kUser, Query(Relation::kRightOf))), (IdList{1}));
  EXPECT_EQ(Ids(Relate(world, kRobot, Query(Relation::kLeftOf))), (IdList{1}));
}

TEST(RelationsTest, InFrontOfTheViewerIsAheadOfItsBody) {
  const WorldView world = Scene({{1, 0.0, 0.0}, {2, -0.49, 0.0}, {3, 0.4, 0.2}});
  const auto ahead = Relate(world, kUser, Query(Relation::kInFrontOf));
  EXPECT_EQ(Ids(ahead), (IdList{2, 1, 3})) << "everything on the table is ahead of the user, the far side most";
  EXPECT_EQ(Ids(Relate(world, kUser, Query(Relation::kBehind))), (IdList{}));
  // The robot's head stands over x = -0.5: the object at x = -0.49 is within the band of it.
  EXPECT_EQ(Ids(Relate(world, kRobot, Query(Relation::kInFrontOf))), (IdList{3, 1}));
}

TEST(RelationsTest, NearAndFarBetweenObjectsHaveABandOfNeither) {
  const WorldView world = Scene({{1, 0.0, 0.0}, {2, 0.1, 0.0}, {3, 0.0, 0.2}, {4, -0.3, 0.4}, {5, 0.04, 0.03}});
  const auto near = Relate(world, kTop, Query(Relation::kNear, 1));
  EXPECT_EQ(Ids(near), (IdList{5, 2}));
  EXPECT_NEAR(ScoreOf(*near, 2), (0.15 - 0.1) / 0.075, 1e-9);
  EXPECT_EQ(ScoreOf(*near, 5), 1.0) << "touching is fully near";
  const auto far = Relate(world, kTop, Query(Relation::kFar, 1));
  EXPECT_EQ(Ids(far), (IdList{4})) << "o3, 0.2 m away, is neither near nor far";
  EXPECT_NEAR(ScoreOf(*far, 4), (0.5 - 0.3) / 0.3, 1e-9);
}

TEST(RelationsTest, NearTheViewerIsMeasuredOnTheTableFromItsBody) {
  // The user's head is over x = 0.75: 0.35 m, 0.65 m and 1.15 m away in the table plane.
  const WorldView world = Scene({{1, 0.4, 0.0}, {2, 0.1, 0.0}, {3, -0.4, 0.0}});
  EXPECT_EQ(Ids(Relate(world, kUser, Query(Relation::kNear))), (IdList{1}));
  EXPECT_EQ(Ids(Relate(world, kUser, Query(Relation::kFar))), (IdList{3}));
  EXPECT_EQ(Ids(Relate(world, kRobot, Query(Relation::kNear))), (IdList{3}));
}

TEST(RelationsTest, ClosestToOrdersEveryCandidateByDistance) {
  const WorldView world =
      Scene({{1, 0.0, 0.0}, {2, 0.3, 0.0}, {3, 0.0, -0.1}, {4, 0.2, 0.2}, {5, 0.05, 0.0, ObjectStatus::kGone}});
  const auto closest = Relate(world, kTop, Query(Relation::kClosestTo, 1));
  EXPECT_EQ(Ids(closest), (IdList{3, 4, 2}));
  EXPECT_EQ(closest->hits.front().score, 1.0);
  EXPECT_NEAR(ScoreOf(*closest, 2), std::exp(-(0.3 - 0.1) / kClosestScale), 1e-9);
  EXPECT_NEAR(closest->hits.front().distance, 0.1, 1e-12);
}

TEST(RelationsTest, BetweenTwoObjectsIsABandAlongTheSegment) {
  const WorldView world = Scene(
      {{1, 0.0, -0.2}, {2, 0.0, 0.2}, {3, 0.0, 0.0}, {4, 0.1, 0.0}, {5, 0.03, 0.1}, {6, 0.0, 0.3}, {7, 0.0, 0.19}});
  const auto between = Relate(world, kTop, Query(Relation::kBetween, 1, RelationRef{2}));
  EXPECT_EQ(Ids(between), (IdList{3, 5})) << "o4 is off the line, o6 beyond o2, o7 within the band of o2";
  EXPECT_NEAR(ScoreOf(*between, 3), 1.0, 1e-12);
  EXPECT_NEAR(ScoreOf(*between, 5), (1.0 - 0.03 / kBetweenHalfWidth) * std::sqrt(4.0 * 0.75 * 0.25), 1e-9);
  EXPECT_NEAR(between->hits.front().distance, 0.0, 1e-12);
  // The same in anyone's view: between does not depend on the viewer.
  EXPECT_EQ(Ids(Relate(world, kUser, Query(Relation::kBetween, 2, RelationRef{1}))), (IdList{3, 5}));
}

TEST(RelationsTest, BetweenTheViewerAndAnObject) {
  const WorldView world = Scene({{1, -0.3, 0.0}, {2, 0.3, 0.02}, {3, 0.3, 0.3}});
  EXPECT_EQ(Ids(Relate(world, kUser, Query(Relation::kBetween, std::nullopt, RelationRef{1}))), (IdList{2}));
}

TEST(RelationsTest, ObjectsOutOfViewOrOccludedCountAndGoneOnesDoNot) {
  const WorldView world = Scene({{1, 0.0, 0.0},
                                 {2, 0.0, 0.2, ObjectStatus::kOutOfView},
                                 {3, 0.1, 0.3, ObjectStatus::kOccluded},
                                 {4, 0.0, 0.4, ObjectStatus::kGone}});
  const auto left = Relate(world, kTop, Query(Relation::kLeftOf, 1));
  EXPECT_EQ(Ids(left), (IdList{3, 2}));
  EXPECT_EQ(left->hits[0].status, ObjectStatus::kOccluded);
  EXPECT_EQ(left->hits[1].status, ObjectStatus::kOutOfView);
}

TEST(RelationsTest, AnObjectViewerIsNoCandidateAndIsTheViewersBody) {
  const WorldView world = Scene({{1, 0.0, 0.0}, {2, 0.0, 0.1}, {3, 0.0, -0.1}, {4, 0.3, 0.0}});
  // o1 looks toward +x: left is +y.
  const ViewerSpec from_o1{ViewerKind::kObject, Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, 0.0, 0.0), 1};
  EXPECT_EQ(Ids(Relate(world, from_o1, Query(Relation::kLeftOf))), (IdList{2}));
  EXPECT_EQ(Ids(Relate(world, from_o1, Query(Relation::kNear))), (IdList{2, 3}))
      << "o1 itself is not listed, and an object's near is the objects' 0.15 m";
  EXPECT_EQ(Ids(Relate(world, from_o1, Query(Relation::kInFrontOf))), (IdList{4}));
  EXPECT_EQ(Ids(Relate(world, from_o1, Query(Relation::kInFrontOf, 1))), (IdList{4})) << "o1 as ref is the viewer's body";
}

TEST(RelationsTest, BadRefsAreRefusedWithTheRightCode) {
  const WorldView world = Scene({{1, 0.0, 0.0}, {2, 0.0, 0.2}, {3, 0.0, 0.4, ObjectStatus::kGone}});
  const auto expect = [&](const RelationQuery& query, Code code, std::string_view says) {
    const auto answer = Relate(world, kTop, query);
    ASSERT_FALSE(answer);
    EXPECT_EQ(answer.error().code, code);
    EXPECT_NE(answer.error().message.find(says), std::string::npos) << answer.error().message;
  };
  expect(Query(Relation::kBetween, 1), Code::kBadRequest, "ref2");
  expect(Query(Relation::kLeftOf, 1, RelationRef{2}), Code::kBadRequest, "only for relation=between");
  expect(Query(Relation::kBetween, 1, RelationRef{1}), Code::kBadRequest, "the same");
  expect(Query(Relation::kBetween, std::nullopt, RelationRef{std::nullopt}), Code::kBadRequest, "the same");
  expect(Query(Relation::kLeftOf, 9), Code::kUnknownObject, "o9");
  expect(Query(Relation::kLeftOf, 3), Code::kUnknownObject, "gone");
  expect(Query(Relation::kBetween, 1, RelationRef{9}), Code::kUnknownObject, "o9");
}

TEST(RelationsTest, TheViewersErrorsComeThrough) {
  WorldView world = Scene({{1, 0.0, 0.0}});
  world.user_head.reset();
  const auto answer = Relate(world, kUser, Query(Relation::kLeftOf, 1));
  ASSERT_FALSE(answer);
  EXPECT_EQ(answer.error().code, Code::kNotYetSeen);
}

}  // namespace
}  // namespace simrip
