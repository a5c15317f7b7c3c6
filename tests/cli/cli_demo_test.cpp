// SimRip tests — `simrip demo` from outside: recording live while serving, stopping cleanly.
#include <cmath>
#include <future>
#include <set>
#include <thread>

#include "plant/truth_log.hpp"
#include "tests/cli/cli_support.hpp"

namespace simrip {
namespace {

using namespace cli_testing;  // NOLINT: the shared helpers of these tests

// --- demo ---------------------------------------------------------------------------------

class CliDemoTest : public ::testing::Test {
 protected:
  //! Starts `demo` recording one second of bounce into `db_` and reads its tour.
  void Start() {
    demo_ = std::make_unique<ChildProcess>(Simrip(
        {"demo", "--port", "0", "--db", db_.path(), "--scenario", "bounce", "--seconds", "1"}));
    const std::optional<std::string> first = demo_->ReadLine(kStartTimeout);
    ASSERT_TRUE(first.has_value()) << "no listening line; " << demo_->Wait(kExitTimeout).err;
    const auto port = ListeningPort(*first);
    ASSERT_TRUE(port.has_value()) << "the first line should be the listening line: '" << *first << "'";
    port_ = *port;
    // The rest of the tour: where it records, then example queries against this very port.
    for (std::optional<std::string> line; (line = demo_->ReadLine(milliseconds(2000)));) {
      tour_ += *line + "\n";
      if (line->find("simrip say") != std::string::npos) break;
    }
  }

  std::optional<json> Health() {
    const auto reply = testing::HttpGet(port_, "/v1/health");
    if (!reply || reply->status != 200) return std::nullopt;
    return JsonOf(*reply);
  }

  TempEpisodePath db_{"cli-demo"};
  std::unique_ptr<ChildProcess> demo_;
  std::uint16_t port_ = 0;
  std::string tour_;
};

TEST_F(CliDemoTest, RecordsLiveWhileServingAndStopsCleanlyOnSigint) {
  ASSERT_NO_FATAL_FAILURE(Start());
  EXPECT_NE(tour_.find("recording into " + db_.path().string()), std::string::npos) << tour_;
  const std::string url = "http://127.0.0.1:" + std::to_string(port_);
  EXPECT_NE(tour_.find(url + "/v1/health"), std::string::npos) << tour_;
  EXPECT_NE(tour_.find(url + "/v1/objects"), std::string::npos) << tour_;
  EXPECT_NE(tour_.find("simrip say --server " + url + " \""), std::string::npos) << tour_;

  const std::optional<json> early = Health();
  ASSERT_TRUE(early.has_value());
  EXPECT_EQ((*early)["recording"], true);
  // Recording runs at real time, so a second of episode is still far from done.
  EXPECT_LT((*early)["t_latest"].get<double>(), 1.0) << early->dump();

  double last = 0.0;
  const bool reached_end = PollUntil(milliseconds(10000), [&] {
    const std::optional<json> health = Health();
    if (!health) return false;
    const double t = (*health)["t_latest"];
    EXPECT_GE(t, last) << "t_latest went backwards";
    EXPECT_LE(t, 1.0) << "recorded past --seconds";
    last = t;
    return t == 1.0;
  });
  ASSERT_TRUE(reached_end) << "t_latest never reached 1.0; last " << last;
  // The recording is over but the demo keeps serving it.
  EXPECT_TRUE(PollUntil(milliseconds(5000), [&] { return OpenReader(db_.path())->Finished(); }));
  EXPECT_EQ(testing::HttpGet(port_, "/v1/objects/o1?t=1").value().status, 200);
  EXPECT_EQ(testing::HttpGet(port_, "/v1/objects/o1?t=1.01").value().status, 416);

  demo_->Signal(SIGINT);
  const ChildExit done = demo_->Wait(kExitTimeout);
  EXPECT_FALSE(done.timed_out);
  EXPECT_EQ(done.code, 0) << done.err;
  EXPECT_NE(done.out.find("stopped"), std::string::npos) << done.out;
  const auto reader = OpenReader(db_.path());
  EXPECT_TRUE(reader->Finished());
  EXPECT_EQ(reader->LatestTick(), 100);
  EXPECT_EQ(reader->meta().scenario, "bounce");
  EXPECT_EQ(reader->Inputs(1, 100).size(), 100u);
}

TEST_F(CliDemoTest, TheDefaultRunsTheTabletopAndTheModelLearnsTheUserAndItsObjectsThroughTheCamera) {
  demo_ = std::make_unique<ChildProcess>(Simrip({"demo", "--port", "0", "--db", db_.path(), "--seconds", "4"}));
  const std::optional<std::string> first = demo_->ReadLine(kStartTimeout);
  ASSERT_TRUE(first.has_value());
  port_ = ListeningPort(*first).value_or(0);
  ASSERT_NE(port_, 0) << *first;
  // glance_and_drag: the robot faces the user, then looks down at five tokens; perception
  // confirms each after five frames, so by t=3 the model holds the user's head and all five.
  // Asked at t=3.0 once recorded, whenever the poll gets there: the episode is deterministic.
  ASSERT_TRUE(PollUntil(milliseconds(15000), [&] {
    const std::optional<json> health = Health();
    return health && (*health)["t_latest"].get<double>() >= 3.0;
  }));
  const auto world_reply = testing::HttpGet(port_, "/v1/world?t=3.0");
  ASSERT_TRUE(world_reply && world_reply->status == 200);
  const json world = JsonOf(*world_reply);
  std::multiset<std::string> colours;
  for (const json& object : world["objects"]) {
    colours.insert(object["color"]["name"].get<std::string>());
    EXPECT_EQ(object["status"], "visible") << object.dump();
  }
  EXPECT_EQ(colours, (std::multiset<std::string>{"blue", "green", "purple", "red", "yellow"})) << world.dump();
  // The user sits at the far side (+x), facing the robot.
  ASSERT_FALSE(world["user"]["head"].is_null()) << world.dump();
  EXPECT_GT(world["user"]["head"][0].get<double>(), 0.4);
  // So the user's point of view answers: "what is on my left" names tokens on the robot's right (-y).
  const auto left = testing::HttpGet(port_, "/v1/relations?t=3.0&viewer=user&relation=left_of");
  ASSERT_TRUE(left && left->status == 200) << (left ? left->body : "no answer");
  const json on_left = JsonOf(*left)["objects"];
  ASSERT_FALSE(on_left.empty());
  for (const json& hit : on_left) {
    const auto object = testing::HttpGet(port_, "/v1/objects/" + hit["id"].get<std::string>() + "?t=3.0");
    ASSERT_TRUE(object && object->status == 200);
    EXPECT_LT(JsonOf(*object)["position"][1].get<double>(), 0.0) << hit.dump();
  }
  demo_->Signal(SIGINT);
  EXPECT_EQ(demo_->Wait(kExitTimeout).code, 0);
  EXPECT_EQ(OpenReader(db_.path())->meta().scenario, "glance_and_drag");
}

TEST_F(CliDemoTest, SigintDuringTheRecordingLeavesAFinishedEpisodeOfWhatWasRecorded) {
  demo_ = std::make_unique<ChildProcess>(
      Simrip({"demo", "--port", "0", "--db", db_.path(), "--scenario", "leave_return", "--seconds", "30"}));
  const std::optional<std::string> first = demo_->ReadLine(kStartTimeout);
  ASSERT_TRUE(first.has_value());
  port_ = ListeningPort(*first).value_or(0);
  ASSERT_NE(port_, 0) << *first;
  double seen = -1.0;
  ASSERT_TRUE(PollUntil(milliseconds(5000), [&] {
    const std::optional<json> health = Health();
    if (health) seen = (*health)["t_latest"];
    return seen >= 0.2;
  }));
  demo_->Signal(SIGINT);
  const ChildExit done = demo_->Wait(kExitTimeout);
  EXPECT_FALSE(done.timed_out);
  EXPECT_EQ(done.code, 0) << done.err;
  const auto reader = OpenReader(db_.path());
  EXPECT_TRUE(reader->Finished());
  EXPECT_GE(reader->LatestTick(), std::llround(seen * 100)) << "a tick the server had answered for was lost";
  EXPECT_LT(reader->LatestTick(), 3000) << "stopped long before its 30 s";
}

TEST_F(CliDemoTest, HealthSaysNotRecordingOnceTheRecordingHasEnded) {
  ASSERT_NO_FATAL_FAILURE(Start());
  ASSERT_TRUE(PollUntil(milliseconds(10000), [&] { return OpenReader(db_.path())->Finished(); }))
      << "the recording never finished";
  const bool reported = PollUntil(milliseconds(10000), [&] {
    const std::optional<json> health = Health();
    return health && (*health)["recording"] == false;
  });
  EXPECT_TRUE(reported) << "the episode file is finished but /v1/health still says recording: true";
  EXPECT_EQ(Health().value_or(json{})["t_latest"], 1.0);
}

TEST_F(CliDemoTest, APacedDemoRecordsItsWholeEpisodeAndThenSaysSo) {
  // Ten episode seconds per wall second: the same episode, just sooner.
  demo_ = std::make_unique<ChildProcess>(Simrip(
      {"demo", "--port", "0", "--db", db_.path(), "--scenario", "bounce", "--seconds", "5", "--pace", "10"}));
  const std::optional<std::string> first = demo_->ReadLine(kStartTimeout);
  ASSERT_TRUE(first.has_value()) << "no listening line; " << demo_->Wait(kExitTimeout).err;
  port_ = ListeningPort(*first).value_or(0);
  ASSERT_NE(port_, 0) << *first;
  ASSERT_TRUE(PollUntil(milliseconds(20000), [&] {
    const std::optional<json> health = Health();
    return health && (*health)["recording"] == false;
  })) << "the paced recording never ended";
  EXPECT_EQ(Health().value_or(json{})["t_latest"], 5.0);
  EXPECT_EQ(testing::HttpGet(port_, "/v1/objects/o1?t=5").value().status, 200);
  demo_->Signal(SIGINT);
  const ChildExit done = demo_->Wait(kExitTimeout);
  EXPECT_EQ(done.code, 0) << done.err;
  const auto reader = OpenReader(db_.path());
  EXPECT_TRUE(reader->Finished());
  EXPECT_EQ(reader->LatestTick(), 500);
  EXPECT_EQ(reader->Inputs(1, 500).size(), 500u);
}

// --- demo: the tabletop robot takes commands ---------------------------------------------

//! The first column of the first row `sql` answers from the truth file, as text ("" if none).
std::string TruthScalar(const std::filesystem::path& path, const std::string& sql) {
  sqlite3* db = nullptr;
  sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* statement = nullptr;
  std::string value;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &statement, nullptr) == SQLITE_OK && sqlite3_step(statement) == SQLITE_ROW &&
      sqlite3_column_text(statement, 0) != nullptr) {
    value = reinterpret_cast<const char*>(sqlite3_column_text(statement, 0));
  }
  sqlite3_finalize(statement);
  sqlite3_close(db);
  return value;
}

//! POSTs `body` to /v1/commands; a procedure may take seconds of real time.
std::expected<testing::HttpReply, std::string> PostCommand(std::uint16_t port, const std::string& body) {
  const std::string raw = "POST /v1/commands HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                          "Content-Length: " + std::to_string(body.size()) + "\r\nConnection: close\r\n\r\n" + body;
  return testing::HttpExchange(port, raw, milliseconds(60000));
}

//! `simrip demo` on the crowd tabletop in lock-step, recording into `db`.
std::vector<std::string> LockStepCrowd(const TempEpisodePath& db) {
  return Simrip({"demo", "--port", "0", "--db", db.path(), "--scenario", "crowd", "--lock-step"});
}

//! The port a starting demo says it listens on; 0 when it printed no such line.
std::uint16_t PortOf(ChildProcess& demo) {
  const std::optional<std::string> first = demo.ReadLine(kStartTimeout);
  return first ? ListeningPort(*first).value_or(0) : 0;
}

TEST(CliDemoCommandsTest, TheTabletopRobotTouchesAndWeighsWhatTheModelBelievesAndRefusesWhatItCannot) {
  TempEpisodePath db("cli-demo-commands");
  const std::filesystem::path truth = TruthPathFor(db.path());
  // In lock-step: time passes only while the robot acts, so nothing here hangs on the wall clock.
  ChildProcess demo(LockStepCrowd(db));
  const std::uint16_t port = PortOf(demo);
  ASSERT_NE(port, 0) << demo.Wait(kExitTimeout).err;
  std::string tour;
  for (std::optional<std::string> line; (line = demo.ReadLine(milliseconds(2000)));) {
    tour += *line + "\n";
    if (line->find("/v1/commands") != std::string::npos) break;
  }
  EXPECT_NE(tour.find("/v1/commands"), std::string::npos) << "the tour shows a command: " << tour;
  const auto t_latest = [&] { return JsonOf(testing::HttpGet(port, "/v1/health").value())["t_latest"].get<double>(); };

  // A second's wait lets the camera see the crowd; then a block the model believes within
  // easy reach, once that second is committed.
  const auto looked = PostCommand(port, R"({"action":"wait","seconds":1})");
  ASSERT_TRUE(looked.has_value()) << looked.error();
  ASSERT_EQ(looked->status, 200) << looked->body;
  json target;
  ASSERT_TRUE(PollUntil(milliseconds(20000), [&] {
    const auto reply = testing::HttpGet(port, "/v1/objects?t=latest");
    if (!reply || reply->status != 200) return false;
    const json objects = JsonOf(*reply)["objects"];
    for (const json& object : objects) {
      const double reach = std::hypot(object["position"][0].get<double>() + 0.15, object["position"][1].get<double>());
      if (object["shape"] == "block" && object["status"] == "visible" && reach < 0.15) target = object;
    }
    return target.is_object();
  })) << "perception never instantiated a block within reach";
  ASSERT_TRUE(target.is_object());
  const std::string id = target["id"];

  const auto unknown = PostCommand(port, R"({"action":"touch","object":"o999"})");
  ASSERT_TRUE(unknown.has_value()) << unknown.error();
  EXPECT_EQ(unknown->status, 404);
  EXPECT_EQ(JsonOf(*unknown)["error"]["code"], "unknown_object");
  const auto malformed = PostCommand(port, R"({"action":"juggle","object":")" + id + R"("})");
  ASSERT_TRUE(malformed.has_value());
  EXPECT_EQ(malformed->status, 400);

  // A long wait: once time passes it is in hand, a second command is refused, and a stop
  // halts it where it is.
  const double idle = t_latest();
  auto waiting = std::async(std::launch::async, [&] { return PostCommand(port, R"({"action":"wait","seconds":300})"); });
  ASSERT_TRUE(PollUntil(milliseconds(20000), [&] { return t_latest() > idle; })) << "the wait never ran";
  const auto busy = PostCommand(port, R"({"action":"look_at","point":[0,0,0]})");
  ASSERT_TRUE(busy.has_value());
  EXPECT_EQ(busy->status, 409) << busy->body;
  EXPECT_EQ(JsonOf(*busy)["error"]["code"], "robot_busy");
  const auto stopped = PostCommand(port, R"({"action":"stop"})");
  ASSERT_TRUE(stopped.has_value());
  EXPECT_EQ(stopped->status, 200) << stopped->body;
  const auto halted = waiting.get();
  ASSERT_TRUE(halted.has_value());
  ASSERT_EQ(halted->status, 200) << halted->body;
  EXPECT_EQ(JsonOf(*halted)["outcome"], "failed");
  EXPECT_NE(JsonOf(*halted)["reason"].get<std::string>().find("stopped"), std::string::npos) << halted->body;
  EXPECT_LT(JsonOf(*halted)["t_end"].get<double>(), 300.0);

  const auto touched = PostCommand(port, R"({"action":"touch","object":")" + id + R"("})");
  ASSERT_TRUE(touched.has_value()) << touched.error();
  ASSERT_EQ(touched->status, 200) << touched->body;
  const json outcome = JsonOf(*touched);
  EXPECT_EQ(outcome["action"], "touch");
  EXPECT_EQ(outcome["object"], id);
  EXPECT_EQ(outcome["outcome"], "succeeded") << outcome.dump();
  EXPECT_LT(outcome["t_start"].get<double>(), outcome["t_end"].get<double>());

  // What the robot did is in the episode: a touched event at the tick the answer names.
  ASSERT_TRUE(PollUntil(milliseconds(5000), [&] {
    const auto reply = testing::HttpGet(port, "/v1/events?type=touched&object=" + id);
    return reply && reply->status == 200 && JsonOf(*reply)["events"].size() == 1 &&
           JsonOf(*reply)["events"][0]["tick"] == outcome["tick"];
  })) << "no touched event for " << id;

  // weigh: the answer's reading becomes the object's weight in the model.
  const auto weighed = PostCommand(port, R"({"action":"weigh","object":")" + id + R"("})");
  ASSERT_TRUE(weighed.has_value()) << weighed.error();
  ASSERT_EQ(weighed->status, 200) << weighed->body;
  const json weighing = JsonOf(*weighed);
  ASSERT_EQ(weighing["outcome"], "succeeded") << weighing.dump();
  const json weight = weighing["weight"];
  EXPECT_GT(weight["value"].get<double>(), 0.0);
  EXPECT_EQ(weight["category"], weight["value"].get<double>() >= 0.15 ? "heavy" : "light");
  ASSERT_TRUE(PollUntil(milliseconds(5000), [&] {
    const auto reply = testing::HttpGet(port, "/v1/objects/" + id + "?t=latest");
    return reply && reply->status == 200 && !JsonOf(*reply)["weight"].is_null();
  }));
  const json object = JsonOf(testing::HttpGet(port, "/v1/objects/" + id + "?t=latest").value());
  EXPECT_EQ(object["weight"]["value"], weight["value"]);
  EXPECT_EQ(object["weight"]["category"], weight["category"]);

  demo.Signal(SIGINT);
  EXPECT_EQ(demo.Wait(kExitTimeout).code, 0);

  // The episode's log has what the robot took up, not what the server refused before it.
  std::vector<std::string> logged;
  for (const CommandRow& row : OpenReader(db.path())->Commands()) logged.push_back(row.action);
  EXPECT_EQ(logged, (std::vector<std::string>{"wait", "wait", "stop", "touch", "weigh"}));

  // The plant's truth agrees: during the touch the robot touched the believed block, the
  // true object nearest where the model put it, and nothing else.
  const auto touch_start = std::llround(outcome["t_start"].get<double>() * 100);
  const auto touch_end = std::llround(outcome["t_end"].get<double>() * 100);
  const std::string sample = std::to_string(touch_start / 10 * 10);
  const std::string nearest = TruthScalar(
      truth, "SELECT object FROM truth_poses WHERE tick = " + sample + " ORDER BY (x - " +
                      std::to_string(target["position"][0].get<double>()) + ") * (x - " +
                      std::to_string(target["position"][0].get<double>()) + ") + (y - " +
                      std::to_string(target["position"][1].get<double>()) + ") * (y - " +
                      std::to_string(target["position"][1].get<double>()) + ") LIMIT 1");
  const std::string during = " FROM truth_contacts WHERE part <> 'hand' AND tick BETWEEN " +
                             std::to_string(touch_start) + " AND " + std::to_string(touch_end);
  EXPECT_EQ(TruthScalar(truth, "SELECT group_concat(DISTINCT object)" + during), nearest);
  EXPECT_NE(TruthScalar(truth, "SELECT count(*)" + during), "0");
  // The weighing held it in the fingers, for longer than the touch.
  EXPECT_GT(std::stoi(TruthScalar(truth, "SELECT count(*) FROM truth_contacts WHERE part = 'finger' AND object = " +
                                                  nearest + " AND tick > " + std::to_string(touch_end))),
            50);
}

TEST(CliDemoLockStepTest, TimeStandsStillUntilAClientLetsItPassAndPerceptionSeesMeanwhile) {
  TempEpisodePath db("cli-demo-lock-step");
  const std::filesystem::path truth = TruthPathFor(db.path());
  ChildProcess demo(LockStepCrowd(db));
  const std::uint16_t port = PortOf(demo);
  ASSERT_NE(port, 0) << demo.Wait(kExitTimeout).err;
  const auto health = [&] { return JsonOf(testing::HttpGet(port, "/v1/health").value()); };
  EXPECT_EQ(health()["clock"], "lock_step");
  // crowd has no script: nothing moves, so no time passes and the camera has seen nothing yet.
  const json still = health();
  std::this_thread::sleep_for(milliseconds(300));
  EXPECT_EQ(health()["t_latest"], still["t_latest"]);
  const auto waited = PostCommand(port, R"({"action":"wait","seconds":2})");
  ASSERT_TRUE(waited.has_value());
  ASSERT_EQ(waited->status, 200) << waited->body;
  const json outcome = JsonOf(*waited);
  EXPECT_NEAR(outcome["t_end"].get<double>() - outcome["t_start"].get<double>(), 2.0, 0.011);
  // The tick it ended in is committed, and time stands still again after it.
  const double t_end = outcome["tick"].get<double>() * 0.01;
  EXPECT_TRUE(PollUntil(milliseconds(5000), [&] { return std::abs(health()["t_latest"].get<double>() - t_end) < 1e-9; }));
  std::this_thread::sleep_for(milliseconds(300));
  EXPECT_NEAR(health()["t_latest"].get<double>(), t_end, 1e-9);
  const auto objects = testing::HttpGet(port, "/v1/objects?t=latest");
  ASSERT_TRUE(objects.has_value());
  EXPECT_GE(JsonOf(*objects)["objects"].size(), 10u) << "two seconds of frames show the crowd";
  demo.Signal(SIGINT);
  EXPECT_EQ(demo.Wait(kExitTimeout).code, 0);
}

TEST(CliDemoRefusesTest, AnExistingDbFileIsLeftAlone) {
  TempEpisodePath existing("cli-demo-existing");
  ASSERT_NO_FATAL_FAILURE(RecordInProcess(existing.path(), "bounce", 100));
  const std::string bytes = FileBytes(existing.path());
  const ChildExit done = testing::Run(Simrip(
      {"demo", "--port", "0", "--db", existing.path(), "--scenario", "bounce", "--seconds", "1"}));
  EXPECT_EQ(done.code, 1);
  EXPECT_EQ(done.out.find("listening"), std::string::npos) << done.out;
  ExpectOneLineNaming(done.err, existing.path().string());
  ExpectUntouched(existing.path(), bytes);
}

TEST(CliDemoRefusesTest, AnUnknownScenarioIsBadUsage) {
  TempEpisodePath db("cli-demo-unknown");
  const ChildExit done = testing::Run(Simrip({"demo", "--port", "0", "--db", db.path(), "--scenario", "juggle"}));
  EXPECT_EQ(done.code, 2);
  ExpectOneLineNaming(done.err, "juggle");
  EXPECT_FALSE(std::filesystem::exists(db.path()));
}

TEST(CliDemoRefusesTest, APaceOutsideItsRangeOrNotANumberIsBadUsage) {
  TempEpisodePath db("cli-demo-pace");
  for (const char* pace : {"0", "0.05", "100", "x"}) {
    const ChildExit done = testing::Run(
        Simrip({"demo", "--port", "0", "--db", db.path(), "--scenario", "bounce", "--seconds", "1", "--pace", pace}));
    EXPECT_EQ(done.code, 2) << "--pace " << pace;
    EXPECT_NE(done.err.find("--pace"), std::string::npos) << "--pace " << pace << ": " << done.err;
    EXPECT_EQ(done.out.find("listening"), std::string::npos) << done.out;
    EXPECT_FALSE(std::filesystem::exists(db.path()));
  }
}

TEST(CliDemoRefusesTest, LockStepNeedsATabletopAndExcludesAPace) {
  TempEpisodePath db("cli-demo-lock-step");
  for (const std::vector<std::string>& extra : {std::vector<std::string>{"--scenario", "bounce"},
                                                std::vector<std::string>{"--scenario", "crowd", "--pace", "2"}}) {
    std::vector<std::string> args{"demo", "--port", "0", "--db", db.path(), "--lock-step"};
    args.insert(args.end(), extra.begin(), extra.end());
    const ChildExit done = testing::Run(Simrip(args));
    EXPECT_EQ(done.code, 2) << extra.back();
    EXPECT_NE(done.err.find(extra.back() == "2" ? "--pace" : "tabletop"), std::string::npos) << done.err;
    EXPECT_EQ(done.out.find("listening"), std::string::npos) << done.out;
    EXPECT_FALSE(std::filesystem::exists(db.path()));
  }
}

}  // namespace
}  // namespace simrip
