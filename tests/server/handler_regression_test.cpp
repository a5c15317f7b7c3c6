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
// service's StepTicks rounded it to a stride of one tick. A huge step is either refused or means
// a single sample at `from`.
TEST(HandlerRegressionTest, ATrackStepBeyondTheTickRangeAnswersAtOnce) {
  FakeQueryService service;
  for (const char* step : {"0.7777E77", "1e300", "9.3e16"}) {
    const Response response =
        Get(service, std::string("/v1/objects/o1/track?from=0&to=5&step=") + step);
    if (response.status == 200) {
      const nlohmann::json body = Body(response);
      ASSERT_EQ(body["samples"].size(), 1u) << step << ": " << response.body;
      EXPECT_EQ(body["samples"][0]["t"], 0.0) << step;
    } else {
      ExpectError(response, 400, "bad_request", "step");
    }
  }
}

}  // namespace
}  // namespace simrip::testing
