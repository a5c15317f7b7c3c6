// SimRip — requests the handler fuzzer (tests/fuzz) found to misbehave, kept as tests so the fix
// stays fixed. Each names the input's shape and what went wrong.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "server/handler.hpp"
#include "tests/server/fake_query_service.hpp"
#include "tests/server/server_test_util.hpp"

namespace simrip::testing {
namespace {

// A step so large that step/dt leaves the range of a tick: the fake's sampling loop rounded every
// sample to the same out-of-range tick and never ended (libFuzzer: timeout), and the real
// service's StepTicks rounded it to a stride of one tick. Such steps are refused before any
// service is asked; the longest allowed step still answers one sample at `from`.
TEST(HandlerRegressionTest, ATrackStepBeyondTheTickRangeIsRefusedAtOnce) {
  for (const char* step : {"0.7777E77", "1e300", "9.3e16", "1000001"}) {
    FakeQueryService service;
    ExpectError(Get(service, std::string("/v1/objects/o1/track?from=0&to=5&step=") + step), 400, "bad_request",
                "at most 1000000 seconds");
    ExpectError(Get(service, std::string("/v1/world/track?from=0&to=5&step=") + step), 400, "bad_request",
                "at most 1000000 seconds");
    EXPECT_TRUE(service.QueryCalls().empty()) << step;
  }
  FakeQueryService service;
  const Response longest = Get(service, "/v1/objects/o1/track?from=0&to=5&step=1e6");
  ASSERT_EQ(longest.status, 200) << longest.body;
  const nlohmann::json body = Body(longest);
  ASSERT_EQ(body["samples"].size(), 1u) << longest.body;
  EXPECT_EQ(body["samples"][0]["t"], 0.0);
}

}  // namespace
}  // namespace simrip::testing
