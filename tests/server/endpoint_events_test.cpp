// SimRip — tests of GET /v1/events through the handler, over the fake episode's five events.
#include "server/endpoint_events.hpp"

#include <gtest/gtest.h>

#include "tests/server/fake_query_service.hpp"
#include "tests/server/server_test_util.hpp"

namespace simrip::testing {
namespace {

std::vector<std::string> Types(const Response& response) {
  std::vector<std::string> types;
  const nlohmann::json body = Body(response);  // bound first: a temporary's element would dangle
  for (const auto& event : body["events"]) types.push_back(event["type"]);
  return types;
}

TEST(EventsEndpoint, DefaultsToTheWholeEpisodeOldestFirst) {
  FakeQueryService service;
  const Response response = Get(service, "/v1/events");
  ASSERT_EQ(response.status, 200) << response.body;
  EXPECT_EQ(Types(response), (std::vector<std::string>{"appeared", "appeared", "left_view", "collided", "user_moved"}));
  const auto calls = service.QueryCalls();
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_FALSE(calls[0].t.latest);
  EXPECT_EQ(calls[0].t.seconds, 0.0);
  EXPECT_TRUE(calls[0].to.latest);
}

TEST(EventsEndpoint, EachEventHasItsTimeTickAndObjects) {
  FakeQueryService service;
  const nlohmann::json events = Body(Get(service, "/v1/events?from=4&to=8"))["events"];
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0], (nlohmann::json{{"t", 5.0}, {"tick", 500}, {"type", "collided"}, {"object", "o1"}, {"other", "o2"}}));
  // user_moved concerns no object: the field is absent rather than a made-up id.
  EXPECT_EQ(events[1], (nlohmann::json{{"t", 7.0}, {"tick", 700}, {"type", "user_moved"}}));
}

TEST(EventsEndpoint, FiltersByTypeAndObject) {
  FakeQueryService service;
  EXPECT_EQ(Types(Get(service, "/v1/events?type=appeared")), (std::vector<std::string>{"appeared", "appeared"}));
  // "when did o2 leave the view": o2 as either partner of the collision counts too.
  EXPECT_EQ(Types(Get(service, "/v1/events?object=o2")), (std::vector<std::string>{"appeared", "left_view", "collided"}));
  const nlohmann::json left = Body(Get(service, "/v1/events?object=o2&type=left_view"))["events"];
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left[0]["t"], 2.5);
}

TEST(EventsEndpoint, UnknownTypeListsTheTypes) {
  FakeQueryService service;
  ExpectError(Get(service, "/v1/events?type=exploded"), 400, "bad_request", "collided");
  EXPECT_TRUE(service.QueryCalls().empty());
}

TEST(EventsEndpoint, BadObjectIdsAndUnknownObjectsAre404) {
  FakeQueryService service;
  ExpectError(Get(service, "/v1/events?object=o01"), 404, "unknown_object", "o01");
  ExpectError(Get(service, "/v1/events?object=o9"), 404, "unknown_object");
}

TEST(EventsEndpoint, UnknownParametersAndBadTimesAreRefused) {
  FakeQueryService service;
  ExpectError(Get(service, "/v1/events?form=1"), 400, "bad_request", "from, to, type, object");
  ExpectError(Get(service, "/v1/events?from=abc"), 400, "bad_request", "from");
  ExpectError(Get(service, "/v1/events?to=99"), 416, "after_latest");
}

}  // namespace
}  // namespace simrip::testing
