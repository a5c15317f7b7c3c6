// SimRip — tests of the pure request handler: every route, error mapping and malformed input.
#include "server/handler.hpp"
#include "server/endpoint_world.hpp"
#include "web/web_assets.hpp"

#include <gtest/gtest.h>

#include "tests/server/fake_query_service.hpp"
#include "tests/server/server_test_util.hpp"

namespace simrip::testing {
namespace {

class HandlerTest : public ::testing::Test {
 protected:
  FakeQueryService service;
};

// --- routes -------------------------------------------------------------------------------

TEST_F(HandlerTest, HealthReportsEpisodeAndLatestTime) {
  const Response response = Get(service, "/v1/health");
  ASSERT_EQ(response.status, 200);
  EXPECT_EQ(response.content_type, "application/json");
  EXPECT_EQ(Body(response), (nlohmann::json{{"status", "ok"},
                                            {"episode", "ep-test"},
                                            {"t_latest", 10.0},
                                            {"recording", true},
                                            {"episodes", 1}}));
  EXPECT_EQ(Header(response, "Cache-Control"), "no-store");
}

TEST_F(HandlerTest, EpisodesListsTheEpisodeWithItsRange) {
  const Response response = Get(service, "/v1/episodes");
  ASSERT_EQ(response.status, 200);
  const nlohmann::json body = Body(response);
  ASSERT_EQ(body["episodes"].size(), 1u);
  EXPECT_EQ(body["episodes"][0], (nlohmann::json{{"id", "ep-test"},
                                                 {"scenario", "two_objects"},
                                                 {"seed", 42},
                                                 {"started_at", "2024-05-01T10:00:00Z"},
                                                 {"dt", 0.01},
                                                 {"t_first", 0.0},
                                                 {"t_latest", 10.0},
                                                 {"tick_latest", 1000},
                                                 {"recording", true},
                                                 {"finished", false},
                                                 {"object_count", 2},
                                                 {"size_bytes", 123456},
                                                 {"scene_file", nullptr}}));
  EXPECT_EQ(Header(response, "Cache-Control"), "no-store");
}

TEST_F(HandlerTest, WorldDefaultsToLatestAndHasRobotAndUser) {
  const Response response = Get(service, "/v1/world");
  ASSERT_EQ(response.status, 200) << response.body;
  const nlohmann::json body = Body(response);
  EXPECT_EQ(body["t"], 10.0);
  EXPECT_EQ(body["tick"], 1000);
  ASSERT_EQ(body["objects"].size(), 2u);
  EXPECT_EQ(body["objects"][0]["id"], "o1");
  EXPECT_EQ(body["objects"][1]["id"], "o2");
  const nlohmann::json& robot = body["robot"];
  ASSERT_EQ(robot["joints"].size(), 7u);
  EXPECT_EQ(robot["joints"][0], 0.1);  // the float 0.1f shown as 0.1, not 0.10000000149...
  EXPECT_EQ(robot["forces"][2], -2.25);
  EXPECT_EQ(robot["gripper"], 0.3);
  EXPECT_EQ(robot["head_pose"]["position"], (nlohmann::json{-0.4, 0.0, 0.5}));
  EXPECT_EQ(robot["head_pose"]["quaternion"], (nlohmann::json{0.5, 0.5, -0.5, 0.5}));
  EXPECT_EQ(body["user"], (nlohmann::json{{"head", {0.6, 0.0, 0.4}}}));
  ASSERT_EQ(service.QueryCalls().size(), 1u);
  EXPECT_TRUE(service.QueryCalls()[0].t.latest);
}

TEST_F(HandlerTest, WorldWithoutRobotOrUserHasNulls) {
  service.with_robot = false;
  const nlohmann::json body = Body(Get(service, "/v1/world?t=3"));
  ASSERT_TRUE(body.contains("robot"));
  ASSERT_TRUE(body.contains("user"));
  EXPECT_TRUE(body["robot"].is_null());
  EXPECT_TRUE(body["user"].is_null());
}

TEST_F(HandlerTest, ObjectsAtATimeListOnlyWhatHadAppeared) {
  const Response response = Get(service, "/v1/objects?t=1.5");
  ASSERT_EQ(response.status, 200) << response.body;
  const nlohmann::json body = Body(response);
  EXPECT_EQ(body["t"], 1.5);
  EXPECT_EQ(body["tick"], 150);
  ASSERT_EQ(body["objects"].size(), 1u);
  EXPECT_EQ(body["objects"][0]["id"], "o1");
  EXPECT_FALSE(body.contains("robot"));
  ASSERT_EQ(service.QueryCalls().size(), 1u);
  EXPECT_FALSE(service.QueryCalls()[0].t.latest);
  EXPECT_EQ(service.QueryCalls()[0].t.seconds, 1.5);
}

TEST_F(HandlerTest, ObjectAnswersWhereItWasWithTimeAndTick) {
  const Response response = Get(service, "/v1/objects/o1?t=2.5");
  ASSERT_EQ(response.status, 200) << response.body;
  EXPECT_EQ(Body(response), (nlohmann::json{{"id", "o1"},
                                            {"shape", "ball"},
                                            {"color", {{"name", "blue"}, {"rgb", {20, 40, 220}}}},
                                            {"size", {{"radius", 0.03}}},
                                            {"mass", 0.05},
                                            {"position", {0.25, 0.2, 0.03}},
                                            {"velocity", {0.1, 0.0, 0.0}},
                                            {"status", "visible"},
                                            {"last_seen", 2.5},
                                            {"weight", nullptr},
                                            {"t", 2.5},
                                            {"tick", 250}}));
  ASSERT_EQ(service.QueryCalls().size(), 1u);
  EXPECT_EQ(service.QueryCalls()[0].id, 1u);
}

TEST_F(HandlerTest, BlockHasEdgeLengthsAndItsStatus) {
  const nlohmann::json body = Body(Get(service, "/v1/objects/o2"));
  EXPECT_EQ(body["shape"], "block");
  EXPECT_EQ(body["size"], (nlohmann::json{{"x", 0.04}, {"y", 0.05}, {"z", 0.06}}));
  EXPECT_EQ(body["status"], "out_of_view");
}

TEST_F(HandlerTest, TrackSamplesFromToByStep) {
  const Response response = Get(service, "/v1/objects/o1/track?from=0&to=1&step=0.5");
  ASSERT_EQ(response.status, 200) << response.body;
  const nlohmann::json body = Body(response);
  EXPECT_EQ(body["id"], "o1");
  ASSERT_EQ(body["samples"].size(), 3u);
  EXPECT_EQ(body["samples"][1], (nlohmann::json{{"t", 0.5},
                                                {"tick", 50},
                                                {"position", {0.05, 0.2, 0.03}},
                                                {"status", "visible"}}));
  const auto calls = service.QueryCalls();
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_EQ(calls[0].id, 1u);
  EXPECT_EQ(calls[0].t.seconds, 0.0);
  EXPECT_EQ(calls[0].to.seconds, 1.0);
  EXPECT_EQ(calls[0].step, 0.5);
}

TEST_F(HandlerTest, TrackDefaultsFromZeroToLatestEveryTenthOfASecond) {
  const Response response = Get(service, "/v1/objects/o2/track");
  ASSERT_EQ(response.status, 200) << response.body;
  const auto calls = service.QueryCalls();
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_FALSE(calls[0].t.latest);
  EXPECT_EQ(calls[0].t.seconds, 0.0);
  EXPECT_TRUE(calls[0].to.latest);
  EXPECT_EQ(calls[0].step, kDefaultTrackStep);
  // o2 appears at t=2: the fake skips earlier ticks, and the handler passes that through.
  const nlohmann::json body = Body(response);
  ASSERT_FALSE(body["samples"].empty());
  EXPECT_EQ(body["samples"][0]["t"], 2.0);
}

TEST_F(HandlerTest, TrackAcceptsLatestForBothEnds) {
  const Response response = Get(service, "/v1/objects/o1/track?from=latest&to=latest");
  ASSERT_EQ(response.status, 200) << response.body;
  EXPECT_EQ(Body(response)["samples"].size(), 1u);
  EXPECT_TRUE(service.QueryCalls().at(0).t.latest);
}

TEST_F(HandlerTest, OpenApiDocumentIsServedAsJsonAndMayBeCached) {
  const Response response = Get(service, "/v1/openapi.json");
  ASSERT_EQ(response.status, 200);
  EXPECT_EQ(response.content_type, "application/json");
  const nlohmann::json body = Body(response);
  EXPECT_EQ(body["openapi"].get<std::string>().substr(0, 4), "3.0.");
  EXPECT_EQ(Header(response, "Cache-Control"), "max-age=300");
  EXPECT_TRUE(service.Calls().empty());
}

TEST_F(HandlerTest, PercentEncodedPathSegmentsAreDecoded) {
  EXPECT_EQ(Get(service, "/v1/h%65alth").status, 200);
  const Response response = Get(service, "/v1/objects/%6F1?t=1");
  ASSERT_EQ(response.status, 200) << response.body;
  EXPECT_EQ(Body(response)["id"], "o1");
}

// --- the inspector page ----------------------------------------------------------------------

TEST_F(HandlerTest, TheInspectorPageAndEachOfItsFilesAreServedWithTheirTypes) {
  const Response page = Get(service, "/");
  ASSERT_EQ(page.status, 200);
  EXPECT_EQ(page.content_type, "text/html; charset=utf-8");
  EXPECT_NE(page.body.find("<html"), std::string::npos);
  ASSERT_GE(WebAssets().size(), 3u);
  for (const WebAsset& asset : WebAssets()) {
    const Response file = Get(service, "/web/" + std::string(asset.name));
    EXPECT_EQ(file.status, 200) << asset.name;
    EXPECT_EQ(file.body, asset.body) << asset.name;
    EXPECT_EQ(file.content_type, asset.content_type) << asset.name;
  }
  EXPECT_EQ(Get(service, "/web/inspector.js").content_type, "text/javascript; charset=utf-8");
  EXPECT_EQ(Get(service, "/web/inspector.css").content_type, "text/css; charset=utf-8");
  EXPECT_TRUE(service.QueryCalls().empty()) << "the page's files ask nothing of the episode";
}

TEST_F(HandlerTest, AnUnknownViewerFileIs404AndThePageTakesNoParametersOrPosts) {
  const Response missing = Get(service, "/web/nope.js");
  EXPECT_EQ(missing.status, 404);
  EXPECT_EQ(Body(missing)["error"]["code"], "not_found");
  EXPECT_EQ(Get(service, "/web/..%2Fopenapi.json").status, 404);
  EXPECT_EQ(Get(service, "/?x=1").status, 400);
  EXPECT_EQ(Handle({"POST", "/", ""}, service).status, 405);
}

// --- episodes -----------------------------------------------------------------------------

//! Two fake episodes; "ep-late" started later, so it is the default.
class TwoEpisodes final : public EpisodeCatalog {
 public:
  TwoEpisodes() {
    early->id = "ep-early";
    late->id = "ep-late";
    late->started_at = "2024-05-02T10:00:00Z";
    late->t_latest = 4.0;
  }
  QueryResult<std::vector<EpisodeInfo>> List() const override {
    return std::vector<EpisodeInfo>{*early->Episode(), *late->Episode()};
  }
  QueryResult<std::shared_ptr<const QueryService>> Find(std::string_view id) const override {
    if (id.empty() || id == "ep-late") return late;
    if (id == "ep-early") return early;
    return std::unexpected(QueryError{QueryError::Code::kUnknownEpisode, "no such episode; see /v1/episodes"});
  }
  std::size_t size() const override { return 2; }
  QueryResult<std::string> DefaultId() const override { return "ep-late"; }

  std::shared_ptr<FakeQueryService> early = std::make_shared<FakeQueryService>();
  std::shared_ptr<FakeQueryService> late = std::make_shared<FakeQueryService>();
};

Response GetFrom(const EpisodeCatalog& catalog, const std::string& target) { return Handle({"GET", target, ""}, catalog); }

TEST(HandlerEpisodesTest, TheEpisodeParameterChoosesWhichEpisodeAnswers) {
  TwoEpisodes catalog;
  EXPECT_EQ(Body(GetFrom(catalog, "/v1/health"))["episode"], "ep-late");
  EXPECT_EQ(Body(GetFrom(catalog, "/v1/health"))["episodes"], 2);
  EXPECT_EQ(Body(GetFrom(catalog, "/v1/health?episode=ep-early"))["episode"], "ep-early");
  // ep-late ends at t=4, ep-early at t=10: each answers from its own history.
  EXPECT_EQ(GetFrom(catalog, "/v1/objects/o1?t=6").status, 416);
  EXPECT_EQ(GetFrom(catalog, "/v1/objects/o1?t=6&episode=ep-early").status, 200);
  EXPECT_TRUE(catalog.late->QueryCalls().size() == 1 && catalog.early->QueryCalls().size() == 1);
  EXPECT_EQ(GetFrom(catalog, "/v1/objects/o1/track?from=0&to=8&step=1&episode=ep-early").status, 200);
}

TEST(HandlerEpisodesTest, AnUnknownOrEmptyEpisodeIsRefusedBeforeAnyQuery) {
  TwoEpisodes catalog;
  const Response unknown = GetFrom(catalog, "/v1/world?t=1&episode=ep-none");
  EXPECT_EQ(unknown.status, 404);
  EXPECT_EQ(Body(unknown)["error"]["code"], "unknown_episode");
  const Response empty = GetFrom(catalog, "/v1/world?t=1&episode=");
  EXPECT_EQ(empty.status, 400);
  EXPECT_NE(Body(empty)["error"]["message"].get<std::string>().find("/v1/episodes"), std::string::npos);
  EXPECT_TRUE(catalog.early->QueryCalls().empty());
  EXPECT_TRUE(catalog.late->QueryCalls().empty());
}

TEST(HandlerEpisodesTest, EpisodesListsEveryEpisodeAndNamesTheDefault) {
  TwoEpisodes catalog;
  const nlohmann::json listed = Body(GetFrom(catalog, "/v1/episodes"));
  ASSERT_EQ(listed["episodes"].size(), 2u);
  EXPECT_EQ(listed["episodes"][0]["id"], "ep-early");
  EXPECT_EQ(listed["episodes"][1]["id"], "ep-late");
  EXPECT_EQ(listed["episodes"][1]["t_latest"], 4.0);
  EXPECT_EQ(listed["default"], "ep-late");
  // The list is about the server, not one episode: an episode parameter there is a typo.
  EXPECT_EQ(GetFrom(catalog, "/v1/episodes?episode=ep-early").status, 400);
}

// --- error mapping ------------------------------------------------------------------------

struct Mapping {
  QueryError::Code code;
  int status;
  const char* name;
};

class ErrorMappingTest : public ::testing::TestWithParam<Mapping> {};

TEST_P(ErrorMappingTest, EveryEndpointMapsTheServiceErrorToItsStatusAndCode) {
  FakeQueryService service;
  service.fail = QueryError{GetParam().code, "what to do about it"};
  for (const char* target : {"/v1/health", "/v1/episodes", "/v1/world?t=1", "/v1/objects?t=1",
                             "/v1/objects/o1?t=1", "/v1/objects/o1/track?from=0&to=1"}) {
    SCOPED_TRACE(target);
    const Response response = Get(service, target);
    ExpectError(response, GetParam().status, GetParam().name, "what to do about it");
    EXPECT_EQ(Header(response, "Cache-Control"), "no-store");
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllCodes, ErrorMappingTest,
    ::testing::Values(Mapping{QueryError::Code::kBadRequest, 400, "bad_request"},
                      Mapping{QueryError::Code::kUnknownObject, 404, "unknown_object"},
                      Mapping{QueryError::Code::kNotYetSeen, 404, "not_yet_seen"},
                      Mapping{QueryError::Code::kBeforeHistory, 416, "before_history"},
                      Mapping{QueryError::Code::kAfterLatest, 416, "after_latest"},
                      Mapping{QueryError::Code::kInternal, 500, "internal"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST_F(HandlerTest, AServiceThatThrowsGivesInternalNotACrash) {
  service.throws = true;
  ExpectError(Get(service, "/v1/objects/o1?t=1"), 500, "internal", "fake store exploded");
}

TEST_F(HandlerTest, NotYetSeenComesFromTheServiceUnchanged) {
  ExpectError(Get(service, "/v1/objects/o2?t=1"), 404, "not_yet_seen", "appears at t=2");
}

TEST_F(HandlerTest, UnknownObjectComesFromTheServiceUnchanged) {
  ExpectError(Get(service, "/v1/objects/o3?t=1"), 404, "unknown_object", "no such object");
}

// --- times --------------------------------------------------------------------------------

TEST_F(HandlerTest, MalformedTimesAreBadRequestsNamingParameterAndValue) {
  for (const char* value : {"abc", "nan", "NaN", "inf", "-inf", "infinity", "1e400", "0x10",
                            "1.5junk", "1.5 ", "%201.5", "+1", "1,5", "12s", "--1", "1e"}) {
    SCOPED_TRACE(value);
    const Response response = Get(service, std::string("/v1/world?t=") + value);
    const std::string shown = std::string("t=") + (std::string(value) == "%201.5" ? " 1.5" : value);
    ExpectError(response, 400, "bad_request", shown);
    ExpectError(response, 400, "bad_request", "t=latest");
  }
  EXPECT_TRUE(service.QueryCalls().empty()) << "malformed times must not reach the service";
}

TEST_F(HandlerTest, EmptyTimeIsABadRequest) {
  ExpectError(Get(service, "/v1/objects?t="), 400, "bad_request", "t is empty");
  ExpectError(Get(service, "/v1/objects?t"), 400, "bad_request", "t is empty");
}

TEST_F(HandlerTest, OutOfRangeTimeSaysSo) {
  ExpectError(Get(service, "/v1/world?t=1e400"), 400, "bad_request", "out of the range");
}

TEST_F(HandlerTest, NegativeTimesPassThroughToTheService) {
  ExpectError(Get(service, "/v1/objects/o1?t=-1"), 416, "before_history");
  ASSERT_EQ(service.QueryCalls().size(), 1u);
  EXPECT_EQ(service.QueryCalls()[0].t.seconds, -1.0);
}

TEST_F(HandlerTest, HugeTimesPassThroughToTheService) {
  ExpectError(Get(service, "/v1/world?t=1e300"), 416, "after_latest");
  ASSERT_EQ(service.QueryCalls().size(), 1u);
  EXPECT_EQ(service.QueryCalls()[0].t.seconds, 1e300);
}

TEST_F(HandlerTest, DecimalFormsAreAccepted) {
  const std::pair<const char*, double> cases[] = {
      {"1.5", 1.5}, {".5", 0.5}, {"2.", 2.0}, {"1e0", 1.0}, {"1e+0", 1.0}, {"25e-1", 2.5},
      {"%31.5", 1.5}, {"0", 0.0}};
  for (const auto& [text, seconds] : cases) {
    SCOPED_TRACE(text);
    FakeQueryService fresh;
    EXPECT_EQ(Get(fresh, std::string("/v1/world?t=") + text).status, 200);
    ASSERT_EQ(fresh.QueryCalls().size(), 1u);
    EXPECT_EQ(fresh.QueryCalls()[0].t.seconds, seconds);
  }
}

TEST_F(HandlerTest, LatestIsAcceptedSpelledOutAndEncoded) {
  EXPECT_EQ(Get(service, "/v1/world?t=latest").status, 200);
  EXPECT_EQ(Get(service, "/v1/world?t=l%61test").status, 200);
  for (const auto& call : service.QueryCalls()) EXPECT_TRUE(call.t.latest);
  ExpectError(Get(service, "/v1/world?t=LATEST"), 400, "bad_request", "t=LATEST");
}

// --- query strings ------------------------------------------------------------------------

TEST_F(HandlerTest, RepeatedParameterIsRefused) {
  ExpectError(Get(service, "/v1/world?t=1&t=2"), 400, "bad_request", "'t' is given more than once");
  ExpectError(Get(service, "/v1/world?t=1&%74=2"), 400, "bad_request", "more than once");
  EXPECT_TRUE(service.QueryCalls().empty());
}

TEST_F(HandlerTest, MalformedPercentEscapeIsRefused) {
  ExpectError(Get(service, "/v1/world?t=%zz"), 400, "bad_request", "percent-escape");
  ExpectError(Get(service, "/v1/world?t=1%4"), 400, "bad_request", "percent-escape");
  ExpectError(Get(service, "/v1/world?t=1%"), 400, "bad_request", "percent-escape");
}

TEST_F(HandlerTest, InvalidUtf8InAnEchoedValueStillGivesValidJson) {
  const Response response = Get(service, "/v1/world?t=%FF%FE");
  ExpectError(response, 400, "bad_request", "t=");
}

TEST_F(HandlerTest, UnknownParameterIsRefusedNamingWhatTheEndpointTakes) {
  ExpectError(Get(service, "/v1/world?tt=5"), 400, "bad_request", "unknown parameter 'tt'");
  ExpectError(Get(service, "/v1/world?tt=5"), 400, "bad_request", "it takes t");
  ExpectError(Get(service, "/v1/health?verbose=1"), 400, "bad_request", "no parameters");
  ExpectError(Get(service, "/v1/objects/o1/track?t=1"), 400, "bad_request", "from, to, step");
  EXPECT_TRUE(service.QueryCalls().empty());
}

TEST_F(HandlerTest, EmptyQueryPiecesAreIgnored) {
  EXPECT_EQ(Get(service, "/v1/world?").status, 200);
  EXPECT_EQ(Get(service, "/v1/world?&t=1&").status, 200);
  EXPECT_EQ(service.QueryCalls().back().t.seconds, 1.0);
}

// --- object ids ---------------------------------------------------------------------------

TEST_F(HandlerTest, MalformedIdsAreUnknownObjectsWithAHint) {
  for (const char* id : {"x7", "o", "o99999999999", "o4294967296", "O7", "o-1", "o+1", "o07",
                         "o7x", "7", "o%zz", "o%2F1"}) {
    SCOPED_TRACE(id);
    ExpectError(Get(service, std::string("/v1/objects/") + id + "?t=1"), 404, "unknown_object",
                "ids look like o7");
    ExpectError(Get(service, std::string("/v1/objects/") + id + "/track"), 404, "unknown_object",
                "ids look like o7");
  }
  EXPECT_TRUE(service.QueryCalls().empty()) << "malformed ids must not reach the service";
}

TEST_F(HandlerTest, MissingIdIsAnUnknownObject) {
  ExpectError(Get(service, "/v1/objects/"), 404, "unknown_object", "ids look like o7");
  ExpectError(Get(service, "/v1/objects//track"), 404, "unknown_object", "ids look like o7");
}

TEST_F(HandlerTest, IdCheckComesBeforeTimeCheck) {
  ExpectError(Get(service, "/v1/objects/x7?t=abc"), 404, "unknown_object");
}

// --- track parameters ---------------------------------------------------------------------

TEST_F(HandlerTest, StepMustBePositiveAndFinite) {
  for (const char* step : {"0", "-1", "-0", "nan", "inf", "abc", "", "1e400"}) {
    SCOPED_TRACE(step);
    ExpectError(Get(service, std::string("/v1/objects/o1/track?step=") + step), 400,
                "bad_request", "step");
  }
  ExpectError(Get(service, "/v1/objects/o1/track?step=0"), 400, "bad_request",
              "must be greater than 0");
  EXPECT_TRUE(service.QueryCalls().empty());
}

TEST_F(HandlerTest, BadFromOrToIsABadRequestNamingIt) {
  ExpectError(Get(service, "/v1/objects/o1/track?from=abc"), 400, "bad_request", "from=abc");
  ExpectError(Get(service, "/v1/objects/o1/track?to=nan"), 400, "bad_request", "to=nan");
}

TEST_F(HandlerTest, FromAfterToIsRefused) {
  ExpectError(Get(service, "/v1/objects/o1/track?from=5&to=3"), 400, "bad_request",
              "give from <= to");
  ExpectError(Get(service, "/v1/objects/o1/track?from=latest&to=3"), 400, "bad_request",
              "is after to");
  EXPECT_TRUE(service.QueryCalls().empty());
}

TEST_F(HandlerTest, TooManySamplesAreRefusedWithTheLimit) {
  const Response response = Get(service, "/v1/objects/o1/track?from=0&to=10&step=0.00001");
  ExpectError(response, 400, "bad_request", "100000");
  ExpectError(response, 400, "bad_request", "use a larger step");
  ExpectError(Get(service, "/v1/objects/o1/track?step=1e-300"), 400, "bad_request", "limit");
  EXPECT_TRUE(service.QueryCalls().empty());
}

TEST_F(HandlerTest, SampleLimitIsExact) {
  // step 2^-14 s is exact in binary, so the counts are exact: 100000 pass, 100001 do not.
  const std::string step = "&step=0.00006103515625";
  EXPECT_EQ(Get(service, "/v1/objects/o1/track?from=0&to=6.10345458984375" + step).status, 200);
  ExpectError(Get(service, "/v1/objects/o1/track?from=0&to=6.103515625" + step), 400,
              "bad_request", "100001 samples");
  EXPECT_EQ(service.QueryCalls().size(), 1u);
}

TEST_F(HandlerTest, SampleCountOnlyCountsRecordedHistory) {
  // to=1e300 reaches far past t_latest=10: counted over 0..10 the track is small, so the
  // request reaches the service, which reports after_latest rather than a sample-count error.
  ExpectError(Get(service, "/v1/objects/o1/track?from=0&to=1e300&step=0.001"), 416,
              "after_latest");
  ExpectError(Get(service, "/v1/objects/o1/track?from=-5&to=1&step=0.001"), 416,
              "before_history");
  ASSERT_EQ(service.QueryCalls().size(), 2u);
  EXPECT_EQ(service.QueryCalls()[0].to.seconds, 1e300);
  EXPECT_EQ(service.QueryCalls()[1].t.seconds, -5.0);
}

// --- paths and methods --------------------------------------------------------------------

TEST_F(HandlerTest, UnknownPathsAreNotFound) {
  for (const char* target : {"//", "/web", "/v1", "/v1/", "/v1/health/", "/v2/health", "/health",
                             "/v1/objects/o1/track/x", "/v1/objects/o1/tracks", "v1/health",
                             "*", "", "/V1/health", "/v1//health"}) {
    SCOPED_TRACE(target);
    ExpectError(Get(service, target), 404, "not_found", "/v1/openapi.json");
  }
}

TEST_F(HandlerTest, WrongMethodIsNotAllowedWithAllowHeader) {
  for (const char* method : {"POST", "PUT", "DELETE", "HEAD", "get"}) {
    SCOPED_TRACE(method);
    const Response response = Handle(Request{method, "/v1/objects/o1?t=1", ""}, service);
    ExpectError(response, 405, "method_not_allowed", "use GET");
    EXPECT_EQ(Header(response, "Allow"), "GET");
  }
  EXPECT_TRUE(service.Calls().empty());
}

TEST_F(HandlerTest, WrongMethodOnUnknownPathIsNotFound) {
  ExpectError(Handle(Request{"POST", "/v1/nothing", "{}"}, service), 404, "not_found");
}

}  // namespace
}  // namespace simrip::testing
