// SimRip — tests of the endpoint table: path matching, and endpoints a program adds.
#include "server/endpoint_table.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

#include "server/handler.hpp"
#include "tests/server/fake_query_service.hpp"
#include "tests/server/server_test_util.hpp"

namespace simrip {
namespace {

//! The declared path of the API endpoint `path` matches; "" when none does.
std::string PathOf(std::string_view path) {
  const auto match = ApiEndpoints().Match(path);
  return match ? match->endpoint->path : "";
}

TEST(EndpointTableTest, FixedPathsMatchTheirEndpoints) {
  EXPECT_EQ(PathOf("/v1/health"), "/v1/health");
  EXPECT_EQ(PathOf("/v1/episodes"), "/v1/episodes");
  EXPECT_EQ(PathOf("/v1/world"), "/v1/world");
  EXPECT_EQ(PathOf("/v1/objects"), "/v1/objects");
  EXPECT_EQ(PathOf("/v1/openapi.json"), "/v1/openapi.json");
}

TEST(EndpointTableTest, IdSegmentIsCapturedDecoded) {
  const auto object = ApiEndpoints().Match("/v1/objects/o12");
  ASSERT_TRUE(object);
  EXPECT_EQ(object->endpoint->path, "/v1/objects/{id}");
  EXPECT_EQ(object->segment, "o12");
  const auto track = ApiEndpoints().Match("/v1/objects/%6F3/track");
  ASSERT_TRUE(track);
  EXPECT_EQ(track->endpoint->path, "/v1/objects/{id}/track");
  EXPECT_EQ(track->segment, "o3");
}

TEST(EndpointTableTest, AnEncodedSlashStaysInsideItsSegment) {
  const auto match = ApiEndpoints().Match("/v1/objects/o%2F1");
  ASSERT_TRUE(match);
  EXPECT_EQ(match->endpoint->path, "/v1/objects/{id}");
  EXPECT_EQ(match->segment, "o/1");
}

TEST(EndpointTableTest, ABadEscapeIsKeptRawAndMatchesNoFixedSegment) {
  EXPECT_FALSE(ApiEndpoints().Match("/v1/heal%zzth"));
  EXPECT_EQ(ApiEndpoints().Match("/v1/objects/o%zz")->segment, "o%zz");
}

TEST(EndpointTableTest, NearMissesDoNotMatch) {
  for (const char* path : {"", "//", "/web", "/web/a/b.js", "v1/health", "/v1/health/", "/v1//health", "/v1/Health",
                           "/v1/objects/o1/track/", "/v1/objects/o1/x", "/v1/world.json"}) {
    EXPECT_FALSE(ApiEndpoints().Match(path)) << path;
  }
}

TEST(EndpointTableTest, TheInspectorPageIsAtTheRootAndItsFilesUnderWeb) {
  EXPECT_EQ(PathOf("/"), "/");
  const auto file = ApiEndpoints().Match("/web/inspector.js");
  ASSERT_TRUE(file);
  EXPECT_EQ(file->endpoint->path, "/web/{file}");
  EXPECT_EQ(file->segment, "inspector.js");
  EXPECT_EQ(ApiEndpoints().Match("/")->endpoint->method, "GET");
}

TEST(EndpointTableTest, RefusesABadDeclaration) {
  EndpointTable table = ApiEndpoints();
  const auto answer = [](const EndpointCall&) { return Response{}; };
  EXPECT_THROW(table.Add({"GET", "/v1/health", {}, EndpointScope::kServer, answer}), std::invalid_argument);
  EXPECT_THROW(table.Add({"GET", "v1/new", {}, EndpointScope::kServer, answer}), std::invalid_argument);
  EXPECT_THROW(table.Add({"PUT", "/v1/new", {}, EndpointScope::kServer, answer}), std::invalid_argument);
  EXPECT_THROW(table.Add({"GET", "/v1/new", {}, EndpointScope::kServer, nullptr}), std::invalid_argument);
  EXPECT_EQ(table.endpoints().size(), ApiEndpoints().endpoints().size());
}

TEST(EndpointTableTest, AnEndpointTheProgramAddsIsRoutedCheckedAndAnswered) {
  EndpointTable table = ApiEndpoints();
  table.Add({"POST", "/v1/echo/{word}", {"times"}, EndpointScope::kEpisode, [](const EndpointCall& call) {
               Response response;
               response.body = call.segment + "x" + (call.params.Find("times") ? *call.params.Find("times") : "1");
               response.status = call.episode != nullptr ? 200 : 500;
               return response;
             }});
  HandlerOptions options;
  options.endpoints = &table;
  const testing::FakeQueryService service;
  const Response answered = Handle(Request{"POST", "/v1/echo/hi?times=3", ""}, service, options);
  EXPECT_EQ(answered.status, 200);
  EXPECT_EQ(answered.body, "hix3");
  testing::ExpectError(Handle(Request{"GET", "/v1/echo/hi", ""}, service, options), 405, "method_not_allowed", "use POST");
  testing::ExpectError(Handle(Request{"POST", "/v1/echo/hi?time=3", ""}, service, options), 400, "bad_request",
                       "unknown parameter 'time'");
  // The API's own endpoints are still served beside it, and the plain table knows nothing of it.
  EXPECT_EQ(Handle(Request{"GET", "/v1/health", ""}, service, options).status, 200);
  EXPECT_EQ(Handle(Request{"POST", "/v1/echo/hi", ""}, service).status, 404);
}

}  // namespace
}  // namespace simrip
