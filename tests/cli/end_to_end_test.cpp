// SimRip tests — end to end without sockets: a real recorded episode, the real EpisodeQueries
// over its file, and the real request handler, compared with the live world that was recorded.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "query/episode_queries.hpp"
#include "query/object_views.hpp"
#include "recorder/recorder.hpp"
#include "tests/recorded_episode.hpp"
#include "tests/server/server_test_util.hpp"
#include "world/codec.hpp"
#include "scripted/scenario_parts.hpp"
#include "tabletop/scenario_registry.hpp"

namespace simrip {
namespace {

using nlohmann::json;
using testing::ExpectError;
using testing::Get;

constexpr double kDt = 0.01;
const EpisodeClock kClock{std::chrono::milliseconds(10)};
constexpr Tick kTicks = 700;       // 7 s: the ball leaves at 1.5 s and is seen again at 6 s
constexpr Tick kLateTick = 250;    // when o4, the late arrival, first appears
constexpr Tick kBallLeaves = 150;  // leave_return: o1 reported out of view
constexpr Tick kBallBack = 600;    // leave_return: o1 seen again, rolling back

//! "2.50" for tick 250: the decimal a client would write, not a computed double.
std::string SecondsText(Tick tick) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", static_cast<double>(tick) * kDt);
  return text;
}

//! leave_return as scripted, plus one ball that only appears at kLateTick, so "not yet seen"
//! and "appeared later" are exercised over the same recording.
std::function<TickInput(Tick, const World&)> LeaveReturnWithLateArrival() {
  std::shared_ptr<ScriptedScenario> script = MakeScriptedScenario("leave_return", 1, WorldModel{});
  return [script](Tick tick, const World&) {
    TickInput input = script->InputFor(tick);
    if (tick == kLateTick) {
      input.observations.push_back(AppearBall(PaletteColor(3), 0.025, 0.05, 0.25, -0.25));
    }
    return input;
  };
}

Vec3 JsonVec3(const json& value) { return value.get<Vec3>(); }

class EndToEndTest : public ::testing::Test {
 protected:
  // Recorded once per process: ctest runs each test on its own, and this takes ~0.1 s.
  static void SetUpTestSuite() {
    path_ = new testing::TempEpisodePath("end-to-end");
    live_ = new testing::LiveEpisode(
        testing::RecordWithLiveStates(path_->path(), kTicks, LeaveReturnWithLateArrival(), {}, "leave_return"));
  }
  static void TearDownTestSuite() {
    delete live_;
    delete path_;
  }
  void SetUp() override {
    auto opened = EpisodeQueries::Open(path_->path());
    ASSERT_TRUE(opened.has_value()) << opened.error().message;
    queries_ = std::move(*opened);
  }

  static WorldState LiveState(Tick tick) { return DecodeState(live_->states.at(tick)).value(); }
  static ObjectState LiveObject(ObjectId id, Tick tick) {
    const WorldState state = LiveState(tick);
    const ObjectState* object = state.Find(id);
    if (object == nullptr) throw std::runtime_error("no live object " + std::to_string(id));
    return *object;
  }
  json Ok(const std::string& target) const {
    const Response response = Get(*queries_, target);
    EXPECT_EQ(response.status, 200) << target << ": " << response.body;
    return json::parse(response.body);
  }

  static testing::TempEpisodePath* path_;
  static testing::LiveEpisode* live_;
  std::unique_ptr<EpisodeQueries> queries_;
};
testing::TempEpisodePath* EndToEndTest::path_ = nullptr;
testing::LiveEpisode* EndToEndTest::live_ = nullptr;

//! The answer's position and velocity are the live state's, rounded to micrometres.
void ExpectLivePosition(const json& answer, const ObjectState& live) {
  const ObjectView view = ViewOf(live, kClock);
  EXPECT_EQ(JsonVec3(answer["position"]), view.position) << answer.dump();
  EXPECT_EQ(JsonVec3(answer["velocity"]), view.velocity) << answer.dump();
  // And independently of ViewOf: within half a micrometre of the unrounded live body.
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(answer["position"][i].get<double>(), live.body.position[i], 0.5e-6 + 1e-12) << answer.dump();
  }
}

TEST_F(EndToEndTest, WhereWasO1MatchesTheLiveWorldOnAndOffTheTrackGrid) {
  for (Tick tick : {1, 7, 49, 50, 77, 100, 149, 150, 151, 333, 420, 599, 600, 650, 699, 700}) {
    SCOPED_TRACE("tick " + std::to_string(tick));
    const json answer = Ok("/v1/objects/o1?t=" + SecondsText(tick));
    EXPECT_EQ(answer["tick"], tick);
    EXPECT_DOUBLE_EQ(answer["t"].get<double>(), static_cast<double>(tick) * kDt);
    EXPECT_EQ(answer["id"], "o1");
    EXPECT_EQ(answer["shape"], "ball");
    const ObjectState live = LiveObject(1, tick);
    ExpectLivePosition(answer, live);
    EXPECT_EQ(answer["status"], StatusName(live.status));
    EXPECT_DOUBLE_EQ(answer["last_seen"].get<double>(), static_cast<double>(live.last_seen) * kDt);
  }
}

TEST_F(EndToEndTest, ATimeBetweenTicksAnswersWithTheTickAtOrBefore) {
  EXPECT_EQ(Ok("/v1/objects/o1?t=3.339")["tick"], 333);
  EXPECT_EQ(Ok("/v1/objects/o1?t=0.07")["tick"], 7);  // 0.07/0.01 is 6.999...: must not give 6
}

TEST_F(EndToEndTest, AnObjectThatAppearsLaterIsNotYetSeenBeforeItAndFoundAfter) {
  ExpectError(Get(*queries_, "/v1/objects/o4?t=" + SecondsText(kLateTick - 1)), 404, "not_yet_seen",
              "t=" + SecondsText(kLateTick));
  ExpectError(Get(*queries_, "/v1/objects/o4?t=0"), 404, "not_yet_seen");
  const json at = Ok("/v1/objects/o4?t=" + SecondsText(kLateTick));
  EXPECT_EQ(at["tick"], kLateTick);
  ExpectLivePosition(at, LiveObject(4, kLateTick));
  ExpectLivePosition(Ok("/v1/objects/o4?t=5"), LiveObject(4, 500));

  EXPECT_EQ(Ok("/v1/objects?t=" + SecondsText(kLateTick - 1))["objects"].size(), 3u);
  EXPECT_EQ(Ok("/v1/objects?t=" + SecondsText(kLateTick))["objects"].size(), 4u);
}

TEST_F(EndToEndTest, AnIdNoObjectEverHadIsUnknown) {
  ExpectError(Get(*queries_, "/v1/objects/o5?t=1"), 404, "unknown_object", "o5");
  ExpectError(Get(*queries_, "/v1/objects/o5?t=latest"), 404, "unknown_object");
  ExpectError(Get(*queries_, "/v1/objects/o01?t=1"), 404, "unknown_object");  // not canonical
  ExpectError(Get(*queries_, "/v1/objects/o5/track?from=0&to=1"), 404, "unknown_object");
}

TEST_F(EndToEndTest, TimesOutsideTheRecordingAreRefusedWithTheirOwnCodes) {
  ExpectError(Get(*queries_, "/v1/objects/o1?t=-1"), 416, "before_history", "t=0.00");
  ExpectError(Get(*queries_, "/v1/world?t=-0.01"), 416, "before_history");
  // One tick past the end is already too late, and the message names where the episode ends.
  ExpectError(Get(*queries_, "/v1/objects/o1?t=7.01"), 416, "after_latest", "t=7.00");
  ExpectError(Get(*queries_, "/v1/world?t=100"), 416, "after_latest", "t=7.00");
  ExpectError(Get(*queries_, "/v1/objects/o1/track?from=6&to=8"), 416, "after_latest", "t=7.00");
  ExpectError(Get(*queries_, "/v1/objects/o1?t=1e400"), 400, "bad_request");
}

TEST_F(EndToEndTest, LatestIsTheLastRecordedTick) {
  const json answer = Ok("/v1/objects/o1?t=latest");
  EXPECT_EQ(answer["tick"], kTicks);
  EXPECT_DOUBLE_EQ(answer["t"].get<double>(), 7.0);
  ExpectLivePosition(answer, LiveObject(1, kTicks));
  EXPECT_EQ(Ok("/v1/objects/o1?t=7.00")["position"], answer["position"]);
  EXPECT_EQ(Ok("/v1/world")["tick"], kTicks);  // no t means latest too
}

TEST_F(EndToEndTest, TheWorldHasEveryObjectTheRobotAndTheUserAsTheyWere) {
  const Tick tick = 333;
  const json world = Ok("/v1/world?t=" + SecondsText(tick));
  const WorldState live = LiveState(tick);
  EXPECT_EQ(world["tick"], tick);
  ASSERT_EQ(world["objects"].size(), live.objects.size());
  ASSERT_EQ(world["objects"].size(), 4u);
  for (std::size_t i = 0; i < live.objects.size(); ++i) {
    EXPECT_EQ(world["objects"][i]["id"], FormatObjectId(live.objects[i].id));
    ExpectLivePosition(world["objects"][i], live.objects[i]);
    EXPECT_EQ(world["objects"][i]["status"], StatusName(live.objects[i].status));
  }
  EXPECT_EQ(world["objects"][2]["shape"], "block");  // leave_return's third object

  ASSERT_TRUE(live.robot.has_value());
  const json& robot = world["robot"];
  ASSERT_EQ(robot["joints"].size(), 7u);
  ASSERT_EQ(robot["forces"].size(), 7u);
  for (int j = 0; j < kJointCount; ++j) {
    // Sent as the float's shortest decimal: parsing it back as a float gives the sensed bits.
    EXPECT_EQ(robot["joints"][j].get<float>(), live.robot->joints[j]) << j;
    EXPECT_EQ(robot["forces"][j].get<float>(), live.robot->forces[j]) << j;
  }
  EXPECT_EQ(robot["gripper"].get<float>(), live.robot->gripper);
  ASSERT_EQ(robot["head_pose"]["position"].size(), 3u);
  const json& q = robot["head_pose"]["quaternion"];
  ASSERT_EQ(q.size(), 4u);
  double norm = 0.0;
  for (const json& c : q) norm += c.get<double>() * c.get<double>();
  EXPECT_NEAR(norm, 1.0, 1e-9);

  ASSERT_TRUE(live.user_head.has_value());
  EXPECT_EQ(JsonVec3(world["user"]["head"]), *live.user_head);
}

TEST_F(EndToEndTest, TheArmMovesSoTheWorldDiffersBetweenTimes) {
  // Guards the test above against a service that answers one fixed state for every t.
  EXPECT_NE(Ok("/v1/world?t=1")["robot"]["joints"], Ok("/v1/world?t=5")["robot"]["joints"]);
  EXPECT_NE(Ok("/v1/objects/o1?t=1")["position"], Ok("/v1/objects/o1?t=5")["position"]);
}

TEST_F(EndToEndTest, TheTrackFollowsTheBallOutOfViewAndBack) {
  const json track = Ok("/v1/objects/o1/track?from=1&to=7&step=0.5");
  EXPECT_EQ(track["id"], "o1");
  const json& samples = track["samples"];
  ASSERT_EQ(samples.size(), 13u);  // 1.0, 1.5, ... 7.0
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Tick tick = 100 + 50 * static_cast<Tick>(i);
    SCOPED_TRACE("tick " + std::to_string(tick));
    EXPECT_EQ(samples[i]["tick"], tick);
    const ObjectState live = LiveObject(1, tick);
    EXPECT_EQ(JsonVec3(samples[i]["position"]), ViewOf(live, kClock).position);
    const bool away = tick >= kBallLeaves && tick < kBallBack;
    EXPECT_EQ(samples[i]["status"], away ? "out_of_view" : "visible");
  }
  // Out of view the ball is still simulated: it keeps rolling while nobody sees it.
  EXPECT_NE(samples[1]["position"], samples[8]["position"]);
}

TEST_F(EndToEndTest, TheStatusChangesOnTheExactTicksOffTheGrid) {
  const json leaving = Ok("/v1/objects/o1/track?from=1.48&to=1.52&step=0.01")["samples"];
  ASSERT_EQ(leaving.size(), 5u);
  EXPECT_EQ(leaving[1]["tick"], kBallLeaves - 1);
  EXPECT_EQ(leaving[1]["status"], "visible");
  EXPECT_EQ(leaving[2]["status"], "out_of_view");
  const json returning = Ok("/v1/objects/o1/track?from=5.98&to=6.02&step=0.01")["samples"];
  ASSERT_EQ(returning.size(), 5u);
  EXPECT_EQ(returning[1]["status"], "out_of_view");
  EXPECT_EQ(returning[2]["tick"], kBallBack);
  EXPECT_EQ(returning[2]["status"], "visible");
  for (const json& sample : returning) {
    EXPECT_EQ(JsonVec3(sample["position"]), ViewOf(LiveObject(1, sample["tick"]), kClock).position);
  }
}

TEST_F(EndToEndTest, ATrackSkipsTheTimeBeforeTheObjectAppeared) {
  const json samples = Ok("/v1/objects/o4/track?from=2&to=3&step=0.1")["samples"];
  ASSERT_EQ(samples.size(), 6u);  // 2.5 .. 3.0: nothing for 2.0 .. 2.4
  EXPECT_EQ(samples[0]["tick"], kLateTick);
}

TEST_F(EndToEndTest, EventsSayWhenTheBallLeftTheViewAndCameBack) {
  const json left = Ok("/v1/events?type=left_view&object=o1")["events"];
  ASSERT_EQ(left.size(), 1u) << left.dump();
  EXPECT_EQ(left[0]["tick"], kBallLeaves);
  EXPECT_EQ(left[0]["t"], 1.5);
  const json back = Ok("/v1/events?type=entered_view&object=o1")["events"];
  ASSERT_EQ(back.size(), 1u) << back.dump();
  EXPECT_EQ(back[0]["tick"], kBallBack);
  // The late arrival appears once, on its tick; a range before it has no such event.
  const json appeared = Ok("/v1/events?type=appeared&object=o4")["events"];
  ASSERT_EQ(appeared.size(), 1u);
  EXPECT_EQ(appeared[0]["tick"], kLateTick);
  EXPECT_TRUE(Ok("/v1/events?type=appeared&object=o4&to=" + SecondsText(kLateTick - 1))["events"].empty());
}

TEST_F(EndToEndTest, EventsInARangeAreOrderedAndInsideIt) {
  const json events = Ok("/v1/events?from=1&to=3")["events"];
  ASSERT_FALSE(events.empty());
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_GE(events[i]["tick"], 100);
    EXPECT_LE(events[i]["tick"], 300);
    if (i > 0) {
      EXPECT_GE(events[i]["tick"], events[i - 1]["tick"]);
    }
  }
  ExpectError(Get(*queries_, "/v1/events?to=8"), 416, "after_latest");
}

TEST_F(EndToEndTest, AReplayOfTheWorldMatchesTheLiveWorldAtEachSample) {
  const json replay = Ok("/v1/world/track?from=1.4&to=1.6&step=0.05");
  const json& states = replay["states"];
  ASSERT_EQ(states.size(), 5u);
  for (std::size_t i = 0; i < states.size(); ++i) {
    const Tick tick = 140 + 5 * static_cast<Tick>(i);
    SCOPED_TRACE("tick " + std::to_string(tick));
    EXPECT_EQ(states[i]["tick"], tick);
    EXPECT_EQ(states[i], Ok("/v1/world?t=" + SecondsText(tick)));
    const ObjectState live = LiveObject(1, tick);
    EXPECT_EQ(JsonVec3(states[i]["objects"][0]["position"]), ViewOf(live, kClock).position);
    EXPECT_EQ(states[i]["objects"][0]["status"], StatusName(live.status));
  }
}

TEST_F(EndToEndTest, EpisodesAndHealthDescribeTheFinishedRecording) {
  const json health = Ok("/v1/health");
  const json episodes = Ok("/v1/episodes");
  ASSERT_EQ(episodes["episodes"].size(), 1u);
  const json& episode = episodes["episodes"][0];
  EXPECT_EQ(health["status"], "ok");
  EXPECT_EQ(health["episode"], episode["id"]);
  EXPECT_EQ(health["t_latest"], 7.0);
  EXPECT_EQ(health["recording"], false);

  EXPECT_EQ(episode["scenario"], "leave_return");
  EXPECT_EQ(episode["t_first"], 0.0);
  EXPECT_EQ(episode["t_latest"], 7.0);
  EXPECT_EQ(episode["tick_latest"], kTicks);
  EXPECT_EQ(episode["dt"], kDt);
  EXPECT_EQ(episode["object_count"], 4);
  EXPECT_EQ(episode["recording"], false);
  // A finished episode is one plain file: its size is the file's.
  EXPECT_EQ(episode["size_bytes"], std::filesystem::file_size(path_->path()));
  EXPECT_TRUE(episode["id"].get<std::string>().starts_with("leave_return-s1-")) << episode.dump();

  queries_->SetRecording(true);
  EXPECT_EQ(Ok("/v1/health")["recording"], true);
}

TEST_F(EndToEndTest, EveryTimeIsTheDoubleNearestItsTicksDecimal) {
  const json samples = Ok("/v1/objects/o1/track?from=0.01&to=7&step=0.01")["samples"];
  ASSERT_EQ(samples.size(), 700u);
  int wrong = 0;
  for (const json& sample : samples) {
    const double expected = sample["tick"].get<double>() / 100.0;  // the decimal's nearest double
    if (sample["t"].get<double>() != expected && wrong++ == 0) ADD_FAILURE() << "first: " << sample.dump();
  }
  EXPECT_EQ(wrong, 0) << "of 700 samples";
  EXPECT_EQ(Ok("/v1/objects/o1?t=0.7")["t"].dump(), "0.7");
}

// --- an episode that grows while it is served ---------------------------------------------

//! o1 from tick 1, pushed at tick 20; o2 appears at tick 150.
TickInput GrowingScript(Tick tick) {
  TickInput input;
  if (tick == 1) input.observations.push_back(AppearBall(PaletteColor(0), 0.03, 0.1, 0.0, 0.0));
  if (tick == 20) input.observations.push_back(SeenMoving(1, {0.2, -0.1, 0.0}));
  if (tick == 150) input.observations.push_back(AppearBlock(PaletteColor(2), 0.05, 0.2, 0.2, 0.3));
  return input;
}

class GrowingEpisodeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    RecordingPlan plan;
    plan.scenario = "growing";
    auto writer = EpisodeWriter::Create(path_.path(), MetaFor(plan));
    ASSERT_TRUE(writer.has_value()) << writer.error().message;
    writer_ = std::move(*writer);
    recorder_ = std::make_unique<Recorder>(plan.model, *writer_, RecorderOptions{});  // commits every 100
  }
  //! Steps the live world through `tick`, keeping each state; commits fall every 100 ticks.
  void StepThrough(Tick tick) {
    while (recorder_->world().tick() < tick) {
      ASSERT_TRUE(recorder_->Step(GrowingScript(recorder_->world().tick() + 1)).has_value());
      live_.push_back(recorder_->world().Save());
    }
  }
  void Open() {
    auto opened = EpisodeQueries::Open(path_.path());
    ASSERT_TRUE(opened.has_value()) << opened.error().message;
    queries_ = std::move(*opened);
  }
  json Health() const { return json::parse(Get(*queries_, "/v1/health").body); }

  testing::TempEpisodePath path_{"growing"};
  std::unique_ptr<EpisodeWriter> writer_;
  std::unique_ptr<Recorder> recorder_;
  std::vector<WorldState> live_{WorldState{}};  // live_[t] is tick t's state; tick 0 unused
  std::unique_ptr<EpisodeQueries> queries_;
};

TEST_F(GrowingEpisodeTest, TheSameServiceSeesNewCommitsWithoutReopening) {
  StepThrough(100);
  ASSERT_NO_FATAL_FAILURE(Open());
  EXPECT_EQ(Health()["t_latest"], 1.0);
  EXPECT_EQ(Health()["recording"], false);  // nobody told this service; the demo does
  ExpectError(Get(*queries_, "/v1/objects/o1?t=1.5"), 416, "after_latest", "t=1.00");
  // o2 has not appeared in anything committed: as far as the file knows it does not exist.
  ExpectError(Get(*queries_, "/v1/objects/o2?t=1"), 404, "unknown_object");

  StepThrough(199);  // past o2's appearance, but the next commit is only at 200
  EXPECT_EQ(Health()["t_latest"], 1.0) << "uncommitted ticks must not be visible";
  ExpectError(Get(*queries_, "/v1/objects/o1?t=1.5"), 416, "after_latest");

  StepThrough(200);
  EXPECT_EQ(Health()["t_latest"], 2.0);
  const Response answer = Get(*queries_, "/v1/objects/o1?t=1.5");
  ASSERT_EQ(answer.status, 200) << answer.body;
  const json body = json::parse(answer.body);
  EXPECT_EQ(body["tick"], 150);
  EXPECT_EQ(JsonVec3(body["position"]), ViewOf(*live_[150].Find(1), kClock).position);
  ExpectError(Get(*queries_, "/v1/objects/o2?t=1.49"), 404, "not_yet_seen", "t=1.50");
  EXPECT_EQ(json::parse(Get(*queries_, "/v1/objects/o2?t=latest").body)["tick"], 200);
  EXPECT_EQ(json::parse(Get(*queries_, "/v1/episodes").body)["episodes"][0]["object_count"], 2);
  ExpectError(Get(*queries_, "/v1/objects/o1?t=2.01"), 416, "after_latest", "t=2.00");
}

TEST_F(GrowingEpisodeTest, AReplayedTickStaysRightAsTheFileGrowsUnderIt) {
  // A reconstructor left mid-way at tick 150 must step on correctly once more is committed.
  StepThrough(200);
  ASSERT_NO_FATAL_FAILURE(Open());
  ASSERT_EQ(Get(*queries_, "/v1/objects/o1?t=1.55").status, 200);
  StepThrough(400);
  for (Tick tick : {155, 255, 333, 400}) {
    const json body = json::parse(Get(*queries_, "/v1/objects/o1?t=" + SecondsText(tick)).body);
    EXPECT_EQ(body["tick"], tick) << body.dump();
    EXPECT_EQ(JsonVec3(body["position"]), ViewOf(*live_[tick].Find(1), kClock).position) << tick;
  }
  ASSERT_TRUE(recorder_->Finish().has_value());
  EXPECT_EQ(Health()["t_latest"], 4.0);
  EXPECT_EQ(json::parse(Get(*queries_, "/v1/objects/o2?t=latest").body)["tick"], 400);
}

TEST(EmptyEpisodeTest, AnEpisodeWithNothingCommittedAnswersWithoutNegativeTimesOr500s) {
  testing::TempEpisodePath path("nothing-committed");
  auto writer = EpisodeWriter::Create(path.path(), MetaFor(RecordingPlan{}));
  ASSERT_TRUE(writer.has_value()) << writer.error().message;
  auto queries = EpisodeQueries::Open(path.path());
  ASSERT_TRUE(queries.has_value()) << queries.error().message;
  for (const char* target : {"/v1/health", "/v1/episodes", "/v1/world?t=latest", "/v1/world?t=0",
                             "/v1/objects?t=latest", "/v1/objects/o1/track?from=0&to=latest"}) {
    SCOPED_TRACE(target);
    const Response response = Get(**queries, target);
    EXPECT_LT(response.status, 500) << response.body;
    EXPECT_EQ(response.body.find("-0.01"), std::string::npos) << response.body;
  }
}

}  // namespace
}  // namespace simrip
