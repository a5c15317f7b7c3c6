// SimRip — tests of POST /v1/simulate over the fake episode: at t=2 o1 is a blue ball at
// (0.2, 0.2) rolling along +x, o2 a red block at (-0.1, -0.2), out of view.
#include "server/handler.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "tests/server/fake_query_service.hpp"
#include "tests/server/server_test_util.hpp"

namespace simrip::testing {
namespace {

Response Simulate(const QueryService& service, const std::string& body, const std::string& query = "") {
  return Handle(Request{"POST", query.empty() ? "/v1/simulate" : "/v1/simulate?" + query, body}, service);
}

nlohmann::json Ok(const QueryService& service, const std::string& body) {
  const Response response = Simulate(service, body);
  EXPECT_EQ(response.status, 200) << response.body;
  EXPECT_EQ(response.content_type, "application/json");
  return response.status == 200 ? Body(response) : nlohmann::json::object();
}

std::vector<std::string> TrackIds(const nlohmann::json& answer) {
  std::vector<std::string> ids;
  for (const auto& track : answer["tracks"]) ids.push_back(track["id"]);
  return ids;
}

nlohmann::json EventsOfType(const nlohmann::json& answer, const std::string& type) {
  nlohmann::json chosen = nlohmann::json::array();
  for (const auto& event : answer["events"]) {
    if (event["type"] == type) chosen.push_back(event);
  }
  return chosen;
}

//! The fake episode with o2 gone (removed by the model) from t=2.
class GoneBlockService : public FakeQueryService {
 public:
  QueryResult<StateAtTime> StateAt(TimeSpec t) const override {
    QueryResult<StateAtTime> answer = FakeQueryService::StateAt(t);
    for (ObjectState& object : answer->state.objects) {
      if (object.id == 2) object.status = ObjectStatus::kGone;
    }
    return answer;
  }
};

TEST(SimulateEndpoint, AnswersTracksFromTheStartStateInEpisodeTime) {
  FakeQueryService service;
  const nlohmann::json answer = Ok(service, R"({"t":2,"horizon":1})");
  EXPECT_EQ(answer["t"], 2.0);
  EXPECT_EQ(answer["tick"], 200);
  EXPECT_EQ(answer["horizon"], 1.0);
  EXPECT_EQ(answer["step"], 0.1);
  EXPECT_EQ(TrackIds(answer), (std::vector<std::string>{"o1", "o2"}));
  const nlohmann::json samples = answer["tracks"][0]["samples"];
  ASSERT_EQ(samples.size(), 10u);
  EXPECT_EQ(samples[0]["tick"], 210);
  EXPECT_EQ(samples[0]["t"], 2.1);
  EXPECT_EQ(samples[9]["tick"], 300);
  EXPECT_EQ(samples[0]["status"], "visible");
  EXPECT_EQ(answer["tracks"][1]["samples"][0]["status"], "out_of_view");
  // o1 goes on along +x from 0.2 at 0.1 m/s, slowing as friction takes it.
  EXPECT_GT(samples[0]["position"][0].get<double>(), 0.2);
  EXPECT_GT(samples[9]["position"][0].get<double>(), samples[0]["position"][0].get<double>());
  EXPECT_LT(samples[9]["position"][0].get<double>(), 0.3);
  EXPECT_TRUE(answer["events"].is_array());
  const auto calls = service.QueryCalls();
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_EQ(calls[0].method, "StateAt");
  EXPECT_EQ(calls[0].t.seconds, 2.0);
  EXPECT_FALSE(calls[0].t.latest);
}

TEST(SimulateEndpoint, PredictsPastTheLatestTickByDefaultAndOnRequest) {
  FakeQueryService service;
  EXPECT_EQ(Ok(service, R"({"horizon":0.5,"step":0.25})")["tracks"][0]["samples"][1]["tick"], 1050);
  EXPECT_EQ(Ok(service, R"({"t":"latest","horizon":0.5})")["tick"], 1000);
  const auto calls = service.QueryCalls();
  ASSERT_EQ(calls.size(), 2u);
  EXPECT_TRUE(calls[0].t.latest);
  EXPECT_TRUE(calls[1].t.latest);
}

TEST(SimulateEndpoint, APushTowardTheBlockPredictsACollision) {
  FakeQueryService service;
  const nlohmann::json answer = Ok(
      service, R"({"t":2,"horizon":1.5,"changes":[{"action":"push","object":"o1","velocity":[-0.6,-0.8,0]}]})");
  const nlohmann::json collided = EventsOfType(answer, "collided");
  ASSERT_FALSE(collided.empty()) << answer["events"].dump();  // the ball may bounce and hit again
  std::vector<std::string> pair = {collided[0]["object"], collided[0]["other"]};
  std::sort(pair.begin(), pair.end());
  EXPECT_EQ(pair, (std::vector<std::string>{"o1", "o2"}));
  EXPECT_GT(collided[0]["t"].get<double>(), 2.2);
  EXPECT_LT(collided[0]["t"].get<double>(), 3.0);
  EXPECT_TRUE(EventsOfType(Ok(service, R"({"t":2,"horizon":1.5})"), "collided").empty());
}

TEST(SimulateEndpoint, RemoveAndMove) {
  FakeQueryService service;
  const nlohmann::json removed = Ok(service, R"({"t":2,"horizon":0.2,"changes":[{"action":"remove","object":"o2"}]})");
  EXPECT_EQ(TrackIds(removed), (std::vector<std::string>{"o1"}));
  const nlohmann::json gone = EventsOfType(removed, "disappeared");
  ASSERT_EQ(gone.size(), 1u);
  EXPECT_EQ(gone[0], (nlohmann::json{{"t", 2.01}, {"tick", 201}, {"type", "disappeared"}, {"object", "o2"}}));

  const nlohmann::json moved = Ok(
      service, R"({"t":2,"horizon":0.2,"step":0.01,"changes":[{"action":"move","object":"o2","position":[0.1,-0.3,0.03]}]})");
  const nlohmann::json first = moved["tracks"][1]["samples"][0];
  EXPECT_NEAR(first["position"][0].get<double>(), 0.1, 1e-3);
  EXPECT_NEAR(first["position"][1].get<double>(), -0.3, 1e-3);
}

TEST(SimulateEndpoint, TheSameRequestTwiceGivesTheSameAnswer) {
  FakeQueryService service;
  const std::string body =
      R"({"t":2,"horizon":2,"step":0.05,"changes":[{"action":"push","object":"o1","velocity":[-0.6,-0.8,0]}]})";
  const Response a = Simulate(service, body), b = Simulate(service, body);
  ASSERT_EQ(a.status, 200);
  EXPECT_EQ(a.body, b.body);
}

TEST(SimulateEndpoint, RefusesBodiesThatAreNotTheRightJson) {
  FakeQueryService service;
  ExpectError(Simulate(service, ""), 400, "bad_request", "not JSON");
  ExpectError(Simulate(service, R"({"horizon":1,)"), 400, "bad_request", "not JSON");
  ExpectError(Simulate(service, "[1,2]"), 400, "bad_request", "JSON object");
  ExpectError(Simulate(service, R"({"horizn":1})"), 400, "bad_request", "unknown field 'horizn'");
  ExpectError(Simulate(service, R"({"t":1})"), 400, "bad_request", "horizon is required");
  ExpectError(Simulate(service, R"({"horizon":"1"})"), 400, "bad_request", "horizon must be a number");
  ExpectError(Simulate(service, R"({"horizon":1,"step":true})"), 400, "bad_request", "step must be a number");
  ExpectError(Simulate(service, R"({"t":"soon","horizon":1})"), 400, "bad_request", "t must be");
  ExpectError(Simulate(service, R"({"horizon":1,"changes":{}})"), 400, "bad_request", "changes must be an array");
  ExpectError(Simulate(service, R"({"horizon":1})", "t=2"), 400, "bad_request", "unknown parameter 't'");
  EXPECT_TRUE(service.QueryCalls().empty());
}

TEST(SimulateEndpoint, RefusesMalformedChangesNamingTheField) {
  FakeQueryService service;
  const auto change = [&](const std::string& json) {
    return Simulate(service, R"({"t":2,"horizon":1,"changes":[{"action":"remove","object":"o1"},)" + json + "]}");
  };
  ExpectError(change("3"), 400, "bad_request", "changes[1] must be an object");
  ExpectError(change(R"({"object":"o1"})"), 400, "bad_request", "changes[1].action");
  ExpectError(change(R"({"action":"explode","object":"o1"})"), 400, "bad_request", "'explode' is not one of");
  ExpectError(change(R"({"action":"push"})"), 400, "bad_request", "changes[1].object");
  ExpectError(change(R"({"action":"push","object":"o2"})"), 400, "bad_request", "changes[1].velocity must be three");
  ExpectError(change(R"({"action":"move","object":"o2","position":[1,2]})"), 400, "bad_request",
              "changes[1].position must be three");
  ExpectError(change(R"({"action":"move","object":"o2","position":[1,"2",3]})"), 400, "bad_request",
              "changes[1].position");
  ExpectError(change(R"({"action":"move","object":"o2","velocity":[1,2,3]})"), 400, "bad_request",
              "changes[1] has an unknown field 'velocity'; it takes action, object, position");
  ExpectError(change(R"({"action":"remove","object":"o2","why":"x"})"), 400, "bad_request", "unknown field 'why'");
  ExpectError(change(R"({"action":"remove","object":"x2"})"), 404, "unknown_object", "not an object id");
  EXPECT_TRUE(service.QueryCalls().empty());
}

TEST(SimulateEndpoint, RefusesWhatTheSimulationBoundsAndTheStateForbid) {
  FakeQueryService service;
  ExpectError(Simulate(service, R"({"t":2,"horizon":31})"), 400, "bad_request", "at most 30.00 seconds");
  ExpectError(Simulate(service, R"({"t":2,"horizon":0})"), 400, "bad_request", "more than 0");
  ExpectError(Simulate(service, R"({"t":2,"horizon":1,"step":0})"), 400, "bad_request", "step");
  std::string many = R"({"t":2,"horizon":1,"changes":[)";
  for (int i = 0; i < 65; ++i) many += std::string(i ? "," : "") + R"({"action":"remove","object":"o1"})";
  ExpectError(Simulate(service, many + "]}"), 400, "bad_request", "65 changes is more than the limit of 64");
  ExpectError(Simulate(service, R"({"t":2,"horizon":1,"changes":[{"action":"remove","object":"o9"}]})"), 404,
              "unknown_object", "o9 is not in the model at t=2.00");
  // o2 appears at t=2: at t=1 there is nothing to push.
  ExpectError(Simulate(service, R"({"t":1,"horizon":1,"changes":[{"action":"remove","object":"o2"}]})"), 404,
              "unknown_object", "o2 is not in the model at t=1.00");
  ExpectError(Simulate(service, R"({"t":2,"horizon":1,"changes":[{"action":"push","object":"o1","velocity":[99,0,0]}]})"),
              400, "bad_request", "faster than");
  ExpectError(Simulate(service, R"({"t":20,"horizon":1})"), 416, "after_latest");
  ExpectError(Simulate(service, R"({"t":-1,"horizon":1})"), 416, "before_history");
  GoneBlockService gone;
  ExpectError(Simulate(gone, R"({"t":3,"horizon":1,"changes":[{"action":"push","object":"o2","velocity":[1,0,0]}]})"),
              400, "bad_request", "o2 is gone at t=3.00");
  EXPECT_EQ(TrackIds(Ok(gone, R"({"t":3,"horizon":0.1})")), (std::vector<std::string>{"o1"}));
}

}  // namespace
}  // namespace simrip::testing
