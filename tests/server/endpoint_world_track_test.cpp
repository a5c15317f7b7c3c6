// SimRip — tests of GET /v1/world/track (replay) through the handler, over the fake episode.
#include "server/endpoint_world_track.hpp"

#include <gtest/gtest.h>

#include "tests/server/fake_query_service.hpp"
#include "tests/server/server_test_util.hpp"

namespace simrip::testing {
namespace {

TEST(WorldTrackEndpoint, SamplesTheWholeWorldFromToByStep) {
  FakeQueryService service;
  const Response response = Get(service, "/v1/world/track?from=1.5&to=2.5&step=0.5");
  ASSERT_EQ(response.status, 200) << response.body;
  const nlohmann::json body = Body(response);
  EXPECT_EQ(body["from"], 1.5);
  EXPECT_EQ(body["to"], 2.5);
  ASSERT_EQ(body["states"].size(), 3u);
  EXPECT_EQ(body["states"][0]["tick"], 150);
  EXPECT_EQ(body["states"][2]["t"], 2.5);
  // o2 appears at t=2: the replay shows it arrive.
  EXPECT_EQ(body["states"][0]["objects"].size(), 1u);
  EXPECT_EQ(body["states"][1]["objects"].size(), 2u);
  // Each state is the same as /v1/world answers at its time.
  EXPECT_EQ(body["states"][1], Body(Get(service, "/v1/world?t=2")));
}

TEST(WorldTrackEndpoint, DefaultsToTheWholeEpisodeTenTimesASecond) {
  FakeQueryService service;
  const nlohmann::json body = Body(Get(service, "/v1/world/track"));
  ASSERT_EQ(body["states"].size(), 101u);
  EXPECT_EQ(body["states"].back()["t"], 10.0);
}

TEST(WorldTrackEndpoint, RefusesHugeReplaysBeforeComputingAny) {
  FakeQueryService service;
  ExpectError(Get(service, "/v1/world/track?from=0&to=10&step=0.001"), 400, "bad_request", "2000");
  EXPECT_TRUE(service.QueryCalls().empty());
}

TEST(WorldTrackEndpoint, RefusesBadRangesStepsAndParameters) {
  FakeQueryService service;
  ExpectError(Get(service, "/v1/world/track?from=5&to=4"), 400, "bad_request", "from <= to");
  ExpectError(Get(service, "/v1/world/track?step=0"), 400, "bad_request", "greater than 0");
  ExpectError(Get(service, "/v1/world/track?step=-1"), 400, "bad_request", "step");
  ExpectError(Get(service, "/v1/world/track?t=1"), 400, "bad_request", "from, to, step");
  ExpectError(Get(service, "/v1/world/track?from=-1&to=1"), 416, "before_history");
}

}  // namespace
}  // namespace simrip::testing
