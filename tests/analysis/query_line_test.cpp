// SimRip tests — analysis/query_line: every kind's request, and every kind of bad line.
#include "analysis/query_line.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace simrip {
namespace {

AnalysisQuery Parsed(const std::string& line) {
  auto query = ParseQueryLine(line, 7);
  EXPECT_TRUE(query.has_value()) << line << ": " << (query ? "" : query.error());
  return query ? *query : AnalysisQuery{};
}

std::string Refusal(const std::string& line) {
  auto query = ParseQueryLine(line, 1);
  EXPECT_FALSE(query.has_value()) << line << " was accepted";
  return query ? "" : query.error();
}

TEST(QueryLine, ObjectAtATimeIsAGetOfTheObject) {
  const AnalysisQuery query = Parsed(R"({"query":"object","object":"o1","t":2.5,"name":"o1 then"})");
  EXPECT_EQ(query.kind, QueryKind::kObject);
  EXPECT_EQ(query.name, "o1 then");
  EXPECT_EQ(query.line, 7);
  EXPECT_EQ(query.request.method, "GET");
  EXPECT_EQ(query.request.target, "/v1/objects/o1?t=2.5");
  EXPECT_EQ(query.request.body, "");
}

TEST(QueryLine, TimesAreDecimalOrLatestAndMayBeLeftOut) {
  EXPECT_EQ(Parsed(R"({"query":"object","object":"o1"})").request.target, "/v1/objects/o1");
  EXPECT_EQ(Parsed(R"({"query":"object","object":"o1","t":"latest"})").request.target, "/v1/objects/o1?t=latest");
  EXPECT_EQ(Parsed(R"({"query":"object","object":"o1","t":3})").request.target, "/v1/objects/o1?t=3");
  EXPECT_EQ(Parsed(R"({"query":"object","object":"o1","t":1e-5})").request.target, "/v1/objects/o1?t=1e-05");
  EXPECT_FALSE(Parsed(R"({"query":"object","object":"o1"})").name.has_value());
}

TEST(QueryLine, TrackWorldEventsAndRelationsAreGets) {
  EXPECT_EQ(Parsed(R"({"query":"track","object":"o1","from":0,"to":5,"step":0.5})").request.target,
            "/v1/objects/o1/track?from=0&to=5&step=0.5");
  EXPECT_EQ(Parsed(R"({"query":"world","t":"latest"})").request.target, "/v1/world?t=latest");
  EXPECT_EQ(Parsed(R"({"query":"world"})").request.target, "/v1/world");
  EXPECT_EQ(Parsed(R"({"query":"events","type":"collided","object":"o2","from":1,"to":"latest"})").request.target,
            "/v1/events?from=1&to=latest&type=collided&object=o2");
  EXPECT_EQ(Parsed(R"({"query":"relations","t":3,"viewer":"user","relation":"left_of","ref":"viewer"})").request.target,
            "/v1/relations?t=3&viewer=user&relation=left_of&ref=viewer");
  EXPECT_EQ(Parsed(R"({"query":"relations","relation":"near","eye":[0,0,1.5],"look":[0,0,0]})").request.target,
            "/v1/relations?relation=near&eye=0%2C0%2C1.5&look=0%2C0%2C0");
  EXPECT_EQ(Parsed(R"({"query":"relations","relation":"between","ref":"o1","ref2":"o2"})").request.target,
            "/v1/relations?relation=between&ref=o1&ref2=o2");
}

TEST(QueryLine, SimulateIsAPostOfItsFields) {
  const AnalysisQuery query = Parsed(
      R"({"query":"simulate","t":2,"horizon":1,"step":0.5,"changes":[{"action":"push","object":"o1","velocity":[0.3,0,0]}],"name":"push"})");
  EXPECT_EQ(query.kind, QueryKind::kSimulate);
  EXPECT_EQ(query.request.method, "POST");
  EXPECT_EQ(query.request.target, "/v1/simulate");
  EXPECT_EQ(query.request.content_type, "application/json");
  EXPECT_EQ(nlohmann::json::parse(query.request.body),
            nlohmann::json::parse(
                R"({"t":2,"horizon":1,"step":0.5,"changes":[{"action":"push","object":"o1","velocity":[0.3,0,0]}]})"));
  EXPECT_EQ(Parsed(R"({"query":"simulate","horizon":1})").request.body, R"({"horizon":1})");
}

TEST(QueryLine, ValuesArePercentEncoded) {
  EXPECT_EQ(Parsed(R"({"query":"object","object":"o 1/x"})").request.target, "/v1/objects/o%201%2Fx");
  EXPECT_EQ(Parsed(R"({"query":"events","object":"o1&t=2"})").request.target, "/v1/events?object=o1%26t%3D2");
}

TEST(QueryLine, RefusesWhatIsNotAQueryObject) {
  EXPECT_EQ(Refusal("{\"query\":"), "not JSON: give one JSON object per line");
  EXPECT_EQ(Refusal("[1,2]"), R"(not a JSON object: give e.g. {"query":"object","object":"o1","t":2.5})");
  EXPECT_EQ(Refusal(R"({"object":"o1"})"),
            R"("query" is required, a string: one of object, world, track, relations, events, simulate)");
  EXPECT_EQ(Refusal(R"({"query":3})"),
            R"("query" is required, a string: one of object, world, track, relations, events, simulate)");
  EXPECT_EQ(Refusal(R"({"query":"where"})"),
            R"(unknown query "where"; "query" is one of object, world, track, relations, events, simulate)");
}

TEST(QueryLine, RefusesUnknownAndMissingFields) {
  EXPECT_EQ(Refusal(R"({"query":"track","object":"o1","at":1})"),
            R"(unknown field "at" for a track query; it takes object, from, to, step, name)");
  EXPECT_EQ(Refusal(R"({"query":"object","t":1})"), R"("object" is required for a object query)");
  EXPECT_EQ(Refusal(R"({"query":"track"})"), R"("object" is required for a track query)");
  EXPECT_EQ(Refusal(R"({"query":"relations","t":1})"), R"("relation" is required for a relations query)");
  EXPECT_EQ(Refusal(R"({"query":"simulate","t":1})"), R"("horizon" is required for a simulate query)");
}

TEST(QueryLine, RefusesWrongTypes) {
  EXPECT_EQ(Refusal(R"({"query":"object","object":1})"), R"("object" must be a string)");
  EXPECT_EQ(Refusal(R"({"query":"world","t":"soon"})"), R"("t" must be a number of seconds or "latest")");
  EXPECT_EQ(Refusal(R"({"query":"track","object":"o1","step":"0.1"})"), R"("step" must be a number of seconds)");
  EXPECT_EQ(Refusal(R"({"query":"relations","relation":"near","eye":[0,0]})"),
            R"("eye" must be three numbers [x, y, z])");
  EXPECT_EQ(Refusal(R"({"query":"world","name":7})"), R"("name" must be a string)");
  EXPECT_EQ(Refusal(R"({"query":"relations","relation":"leftof"})"),
            R"("relation" must be one of left_of, right_of, in_front_of, behind, near, far, closest_to, between)");
  EXPECT_TRUE(Refusal(R"({"query":"events","type":"bumped"})").starts_with(R"("type" must be an event type: appeared, )"));
}

TEST(QueryLine, RefusesBadChanges) {
  EXPECT_EQ(Refusal(R"({"query":"simulate","horizon":1,"changes":{}})"),
            R"("changes" must be an array of changes such as {"action":"push","object":"o1","velocity":[0.3,0,0]})");
  EXPECT_EQ(Refusal(R"({"query":"simulate","horizon":1,"changes":[3]})"), R"("changes" item 0 is not an object)");
  EXPECT_EQ(Refusal(R"({"query":"simulate","horizon":1,"changes":[{"action":"remove","object":"o1"},{"object":"o1"}]})"),
            R"("changes" item 1 needs "action": remove, move or push)");
  EXPECT_EQ(Refusal(R"({"query":"simulate","horizon":1,"changes":[{"action":"throw","object":"o1"}]})"),
            R"("changes" item 0 has an action that is not remove, move or push)");
  EXPECT_EQ(Refusal(R"({"query":"simulate","horizon":1,"changes":[{"action":"remove"}]})"),
            R"("changes" item 0 needs "object", an object id such as "o1")");
  EXPECT_EQ(Refusal(R"({"query":"simulate","horizon":1,"changes":[{"action":"move","object":"o1","position":[1]}]})"),
            R"("changes" item 0 has a position that is not three numbers [x, y, z])");
}

}  // namespace
}  // namespace simrip
