// SimRip — GET /v1/relations called directly on the fake episode: parameters, the answer's
// fields, and every error a client can cause.
//
// The fake at t=3: o1 (blue ball) at (0.3, 0.2), o2 (red block, out of view) at (-0.1, -0.2);
// the user's head at (0.6, 0, 0.4), facing the table centre, so the user's left is -y; the
// robot's head at (-0.4, 0, 0.5) gazing straight up with the top of its image toward -y, so
// its forward is -y and its left +x.
#include "server/handler.hpp"

#include <gtest/gtest.h>

#include "tests/server/fake_query_service.hpp"
#include "tests/server/server_test_util.hpp"

namespace simrip {
namespace {

using testing::Body;
using testing::ExpectError;

Response Relations(const QueryService& service, const std::string& query) {
  const auto params = QueryParams::Parse(query);
  EXPECT_TRUE(params) << query;
  return Handle(Request{"GET", "/v1/relations?" + query, ""}, service);
}

std::vector<std::string> Ids(const Response& response) {
  EXPECT_EQ(response.status, 200) << response.body;
  std::vector<std::string> ids;
  if (response.status != 200) return ids;
  const nlohmann::json body = Body(response);
  for (const auto& object : body["objects"]) ids.push_back(object["id"]);
  return ids;
}

using IdList = std::vector<std::string>;

//! The fake with o1 gone from t=4 on, which the fake itself never reports.
class GoneService : public testing::FakeQueryService {
 public:
  QueryResult<WorldView> WorldAt(TimeSpec t) const override {
    QueryResult<WorldView> world = FakeQueryService::WorldAt(t);
    if (world && world->t >= 4.0) world->objects.front().status = ObjectStatus::kGone;
    return world;
  }
};

TEST(EndpointRelationsTest, WhatIsLeftOfTheUserAnswersInTheUsersFrame) {
  testing::FakeQueryService service;
  const Response response = Relations(service, "t=3&viewer=user&relation=left_of&ref=viewer");
  ASSERT_EQ(response.status, 200) << response.body;
  const nlohmann::json body = Body(response);
  EXPECT_EQ(body["t"], 3.0);
  EXPECT_EQ(body["tick"], 300);
  EXPECT_EQ(body["viewer"], "user");
  EXPECT_EQ(body["relation"], "left_of");
  EXPECT_EQ(body["ref"], "viewer");
  EXPECT_FALSE(body.contains("ref2"));
  EXPECT_EQ(body["dead_band"], 0.02);
  ASSERT_EQ(body["objects"].size(), 1u) << "o1, at y = +0.2, is on the user's right";
  const nlohmann::json& o2 = body["objects"][0];
  EXPECT_EQ(o2["id"], "o2");
  EXPECT_GT(o2["score"].get<double>(), 0.5);
  EXPECT_LE(o2["score"].get<double>(), 1.0);
  EXPECT_EQ(o2["status"], "out_of_view") << "the model believes it is there";
  EXPECT_NEAR(o2["position_in_view"][0].get<double>(), 0.7, 1e-9);
  EXPECT_NEAR(o2["position_in_view"][1].get<double>(), 0.2, 1e-9);
  EXPECT_NEAR(o2["position_in_view"][2].get<double>(), 0.03 - 0.4, 1e-9);
  EXPECT_NEAR(o2["distance"].get<double>(), std::hypot(0.7, 0.2), 1e-9);
  EXPECT_EQ(body["frame"]["origin"], (std::vector<double>{0.6, 0.0, 0.4}));
  EXPECT_NEAR(body["frame"]["forward"][0].get<double>(), -1.0, 1e-12);
  EXPECT_NEAR(body["frame"]["left"][1].get<double>(), -1.0, 1e-12);
  ASSERT_EQ(service.QueryCalls().size(), 1u);
  EXPECT_EQ(service.QueryCalls()[0].method, "WorldAt");
  EXPECT_DOUBLE_EQ(service.QueryCalls()[0].t.seconds, 3.0);
}

TEST(EndpointRelationsTest, TheRefDefaultsToTheViewerAndTheTimeToTheLatest) {
  testing::FakeQueryService service;
  const Response response = Relations(service, "viewer=user&relation=right_of");
  EXPECT_EQ(Ids(response), (IdList{"o1"}));
  EXPECT_EQ(Body(response)["ref"], "viewer");
  EXPECT_EQ(Body(response)["tick"], 1000);
  EXPECT_TRUE(service.QueryCalls()[0].t.latest);
}

TEST(EndpointRelationsTest, OneSceneFromEachViewer) {
  testing::FakeQueryService service;
  EXPECT_EQ(Ids(Relations(service, "t=3&viewer=user&relation=right_of&ref=o2")), (IdList{"o1"}));
  EXPECT_EQ(Ids(Relations(service, "t=3&viewer=top&relation=left_of&ref=o2")), (IdList{"o1"}));
  EXPECT_EQ(Ids(Relations(service, "t=3&viewer=robot&relation=left_of&ref=o2")), (IdList{"o1"}));
  EXPECT_EQ(Ids(Relations(service, "t=3&viewer=robot&relation=behind&ref=o1")), (IdList{"o2"}))
      << "o2 is farther along the robot's gaze";
  EXPECT_EQ(Ids(Relations(service, "t=3&eye=0,1,0.5&look=0,0,0&relation=right_of&ref=o1")), (IdList{"o2"}));
  EXPECT_EQ(Ids(Relations(service, "t=3&viewer=o1&look=0.3,1,0&relation=behind")), (IdList{"o2"}));
  EXPECT_EQ(Body(Relations(service, "t=3&viewer=o1&look=0.3,1,0&relation=behind"))["viewer"], "o1");
  EXPECT_EQ(Body(Relations(service, "t=3&eye=0,1,0.5&look=0,0,0&relation=near"))["viewer"], "eye");
  EXPECT_EQ(Ids(Relations(service, "t=3&viewer=eye&eye=0,1,0.5&look=0,0,0&relation=right_of&ref=o1")), (IdList{"o2"}))
      << "viewer=eye, as answers name it, is allowed beside eye and look";
}

TEST(EndpointRelationsTest, ClosestToAndBetween) {
  testing::FakeQueryService service;
  const Response closest = Relations(service, "t=3&viewer=top&relation=closest_to&ref=o1");
  EXPECT_EQ(Ids(closest), (IdList{"o2"}));
  EXPECT_EQ(Body(closest)["objects"][0]["score"], 1.0);
  // The user's head is over (0.6, 0); o1 is at (0.3, 0.2), off the line to o2 at (-0.1, -0.2).
  const Response between = Relations(service, "t=3&viewer=user&relation=between&ref=viewer&ref2=o2");
  EXPECT_EQ(Ids(between), (IdList{}));
  EXPECT_EQ(Body(between)["ref2"], "o2");
}

TEST(EndpointRelationsTest, UnknownViewersAndRelationsSayWhatIsAllowed) {
  testing::FakeQueryService service;
  ExpectError(Relations(service, "viewer=bob&relation=left_of"), 400, "bad_request", "user, robot, top");
  ExpectError(Relations(service, "relation=left_of"), 400, "bad_request", "viewer is required");
  ExpectError(Relations(service, "viewer=user&relation=leftof"), 400, "bad_request", "left_of, right_of, in_front_of");
  ExpectError(Relations(service, "viewer=user"), 400, "bad_request", "relation is required");
  ExpectError(Relations(service, "viewer=user&relation=left_of&tt=3"), 400, "bad_request", "unknown parameter 'tt'");
  EXPECT_TRUE(service.QueryCalls().empty()) << "nothing is asked of the store for a malformed request";
}

TEST(EndpointRelationsTest, MalformedEyesAndLooksAreBadRequests) {
  testing::FakeQueryService service;
  ExpectError(Relations(service, "eye=0,1,0.5&relation=near"), 400, "bad_request", "look");
  ExpectError(Relations(service, "eye=0,1&look=0,0,0&relation=near"), 400, "bad_request", "three numbers x,y,z");
  ExpectError(Relations(service, "eye=0,1,2,3&look=0,0,0&relation=near"), 400, "bad_request", "not a point");
  ExpectError(Relations(service, "eye=0,x,2&look=0,0,0&relation=near"), 400, "bad_request", "eye");
  ExpectError(Relations(service, "viewer=top&eye=0,1,2&look=0,0,0&relation=near"), 400, "bad_request", "not both");
  ExpectError(Relations(service, "viewer=top&look=0,0,0&relation=near"), 400, "bad_request", "look is only");
  ExpectError(Relations(service, "viewer=o1&relation=near"), 400, "bad_request", "needs look");
  ExpectError(Relations(service, "viewer=eye&look=0,0,0&relation=near"), 400, "bad_request", "viewer=eye needs eye");
  ExpectError(Relations(service, "t=3&eye=0,0,1&look=0,0,1&relation=near"), 400, "bad_request", "look point");
}

TEST(EndpointRelationsTest, RefsAreCheckedAgainstTheEpisode) {
  testing::FakeQueryService service;
  ExpectError(Relations(service, "t=3&viewer=user&relation=left_of&ref=o9"), 404, "unknown_object");
  ExpectError(Relations(service, "t=1&viewer=user&relation=left_of&ref=o2"), 404, "not_yet_seen");
  ExpectError(Relations(service, "t=1&viewer=user&relation=between&ref=o1&ref2=o2"), 404, "not_yet_seen");
  ExpectError(Relations(service, "t=1&viewer=o2&look=0,0,0&relation=near"), 404, "not_yet_seen");
  ExpectError(Relations(service, "t=3&viewer=user&relation=left_of&ref=o01"), 404, "unknown_object", "o7");
  ExpectError(Relations(service, "t=3&viewer=user&relation=left_of&ref=me"), 404, "unknown_object");
  ExpectError(Relations(service, "t=3&viewer=user&relation=between&ref=o1"), 400, "bad_request", "ref2");
  ExpectError(Relations(service, "t=3&viewer=user&relation=near&ref=o1&ref2=o2"), 400, "bad_request", "ref2");
}

TEST(EndpointRelationsTest, AGoneRefHasNoPositionToCompareWith) {
  GoneService service;
  EXPECT_EQ(Ids(Relations(service, "t=3&viewer=top&relation=right_of&ref=o1")), (IdList{"o2"}));
  ExpectError(Relations(service, "t=5&viewer=top&relation=right_of&ref=o1"), 404, "unknown_object", "gone");
  EXPECT_EQ(Ids(Relations(service, "t=5&viewer=top&relation=closest_to&ref=o2")), (IdList{})) << "o1 is no candidate";
}

TEST(EndpointRelationsTest, WithoutATrackedUserTheUserViewerIsNotYetSeen) {
  testing::FakeQueryService service;
  service.with_robot = false;
  ExpectError(Relations(service, "t=3&viewer=user&relation=left_of"), 404, "not_yet_seen", "not tracked");
  ExpectError(Relations(service, "t=3&viewer=robot&relation=left_of"), 404, "not_yet_seen", "robot");
  EXPECT_EQ(Ids(Relations(service, "t=3&viewer=top&relation=left_of")), (IdList{"o1"}));
}

TEST(EndpointRelationsTest, TimesOutsideTheHistoryComeFromTheService) {
  testing::FakeQueryService service;
  ExpectError(Relations(service, "t=20&viewer=user&relation=left_of"), 416, "after_latest");
  ExpectError(Relations(service, "t=-1&viewer=user&relation=left_of"), 416, "before_history");
  ExpectError(Relations(service, "t=soon&viewer=user&relation=left_of"), 400, "bad_request", "t");
  service.fail = QueryError{QueryError::Code::kInternal, "disk on fire"};
  ExpectError(Relations(service, "t=3&viewer=user&relation=left_of"), 500, "internal", "disk on fire");
}

}  // namespace
}  // namespace simrip
