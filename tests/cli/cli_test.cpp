// SimRip tests — the `simrip` command line from outside: the real binary spawned with pipes,
// its exit statuses and messages, the files it writes or must leave alone, and real HTTP to
// the servers it starts.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include "query/episode_queries.hpp"
#include "recorder/scenario_recording.hpp"
#include "server/handler.hpp"
#include "tests/cli/child_process.hpp"
#include "tests/cli/http_client.hpp"
#include "tests/recorded_episode.hpp"
#include "world/scripted_scenario.hpp"

namespace simrip {
namespace {

using nlohmann::json;
using std::chrono::milliseconds;
using testing::ChildExit;
using testing::ChildProcess;
using testing::TempEpisodePath;

// Generous bounds: they only matter when something is broken, and then the test fails.
constexpr milliseconds kStartTimeout{10000};
constexpr milliseconds kExitTimeout{10000};

std::vector<std::string> Simrip(std::vector<std::string> args) {
  args.insert(args.begin(), SIMRIP_EXECUTABLE);
  return args;
}

std::string FileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void WriteFile(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

//! The whole contract for a refusal: a single line on stderr that names the file.
void ExpectOneLineNaming(const std::string& err, const std::string& part) {
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_TRUE(err.ends_with("\n")) << err;
  EXPECT_NE(err.find(part), std::string::npos) << "stderr should name '" << part << "': " << err;
}

//! The file still holds `bytes`, and no SQLite journal or WAL was left beside it.
void ExpectUntouched(const std::filesystem::path& path, const std::string& bytes) {
  EXPECT_EQ(FileBytes(path), bytes) << path << " was modified";
  for (const char* suffix : {"-wal", "-shm", "-journal"}) {
    EXPECT_FALSE(std::filesystem::exists(path.string() + suffix)) << path << suffix << " was created";
  }
}

//! The port from the contract's `listening on http://127.0.0.1:PORT`, if that is the line.
std::optional<std::uint16_t> ListeningPort(const std::string& line) {
  static const std::regex kListening(R"(listening on http://127\.0\.0\.1:([0-9]{1,5}))");
  std::smatch match;
  if (!std::regex_match(line, match, kListening)) return std::nullopt;
  const int port = std::stoi(match[1]);
  if (port <= 0 || port > 65535) return std::nullopt;
  return static_cast<std::uint16_t>(port);
}

//! Records `scenario` in-process, as `simrip record` would, so server tests need no spawn to set up.
void RecordInProcess(const std::filesystem::path& path, const std::string& scenario, Tick ticks) {
  RecordingPlan plan;
  plan.scenario = scenario;
  plan.ticks = ticks;
  const std::atomic<bool> never{false};
  const auto recorded = RecordScenario(plan, path, never);
  ASSERT_TRUE(recorded.has_value()) << recorded.error().message;
  ASSERT_EQ(*recorded, ticks);
}

//! Runs SQL on a file through the C API, creating the file if needed.
void Sqlite(const std::filesystem::path& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* error = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error);
  const std::string message = error != nullptr ? error : "";
  sqlite3_free(error);
  sqlite3_close(db);
  ASSERT_EQ(rc, SQLITE_OK) << message;
}

json JsonOf(const testing::HttpReply& reply) { return json::parse(reply.body); }

std::string ContentType(const testing::HttpReply& reply) {
  const auto found = reply.headers.find("content-type");
  return found == reply.headers.end() ? "(none)" : found->second;
}

std::unique_ptr<EpisodeReader> OpenReader(const std::filesystem::path& path) {
  auto reader = EpisodeReader::Open(path);
  if (!reader) throw std::runtime_error(reader.error().message);
  return std::move(*reader);
}

//! Asks until `done` holds, sleeping briefly between tries; false if `timeout` passes first.
template <typename Done>
bool PollUntil(milliseconds timeout, Done done) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(milliseconds(20));
  }
  return true;
}

// --- usage and listing --------------------------------------------------------------------

TEST(CliUsageTest, ScenariosListsEachBuiltInScenarioWithItsDescription) {
  const ChildExit done = testing::Run(Simrip({"scenarios"}));
  EXPECT_EQ(done.code, 0) << done.err;
  EXPECT_EQ(done.err, "");
  std::istringstream lines(done.out);
  std::vector<std::string> listed;
  for (std::string line; std::getline(lines, line);) listed.push_back(line);
  ASSERT_EQ(listed.size(), 3u) << done.out;
  const std::vector<std::string> names = {"reference", "bounce", "leave_return"};
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_TRUE(listed[i].starts_with(names[i] + " ")) << listed[i];
    const auto& info = Scenarios()[i];
    EXPECT_EQ(info.name, names[i]);
    EXPECT_TRUE(listed[i].ends_with(" " + info.description)) << listed[i];
  }
  EXPECT_NE(listed[2].find("rolls out of view"), std::string::npos) << listed[2];
}

TEST(CliUsageTest, NoSubcommandIsBadUsage) {
  const ChildExit done = testing::Run(Simrip({}));
  EXPECT_EQ(done.code, 2);
  EXPECT_NE(done.err.find("subcommand"), std::string::npos) << done.err;
  EXPECT_EQ(done.out, "");
}

TEST(CliUsageTest, AnUnknownSubcommandIsBadUsage) {
  const ChildExit done = testing::Run(Simrip({"frobnicate"}));
  EXPECT_EQ(done.code, 2);
  EXPECT_FALSE(done.err.empty());
  EXPECT_EQ(done.out, "");
}

TEST(CliUsageTest, HelpOnASubcommandSucceedsAndListsItsOptions) {
  const ChildExit done = testing::Run(Simrip({"record", "--help"}));
  EXPECT_EQ(done.code, 0) << done.err;
  for (const char* option : {"--scenario", "--out", "--seconds", "--seed"}) {
    EXPECT_NE(done.out.find(option), std::string::npos) << option << " missing from:\n" << done.out;
  }
}

// --- record -------------------------------------------------------------------------------

TEST(CliRecordTest, AnUnknownScenarioIsBadUsageNamingTheValidOnes) {
  TempEpisodePath out("cli-unknown");
  const ChildExit done = testing::Run(Simrip({"record", "--scenario", "juggle", "--out", out.path()}));
  EXPECT_EQ(done.code, 2);
  ExpectOneLineNaming(done.err, "juggle");
  for (const char* name : {"reference", "bounce", "leave_return"}) {
    EXPECT_NE(done.err.find(name), std::string::npos) << done.err;
  }
  EXPECT_FALSE(std::filesystem::exists(out.path())) << "a refused recording must not create its file";
}

TEST(CliRecordTest, RecordWithoutOutIsBadUsage) {
  const ChildExit done = testing::Run(Simrip({"record", "--scenario", "bounce"}));
  EXPECT_EQ(done.code, 2);
  EXPECT_NE(done.err.find("--out"), std::string::npos) << done.err;
}

TEST(CliRecordTest, NegativeSecondsAreBadUsage) {
  TempEpisodePath out("cli-negative");
  const ChildExit done =
      testing::Run(Simrip({"record", "--scenario", "bounce", "--seconds", "-3", "--out", out.path()}));
  EXPECT_EQ(done.code, 2);
  EXPECT_NE(done.err.find("--seconds"), std::string::npos) << done.err;
  EXPECT_FALSE(std::filesystem::exists(out.path()));
}

TEST(CliRecordTest, AnExistingFileIsNeverOverwritten) {
  TempEpisodePath out("cli-existing");
  const std::string precious = "someone's notes, not an episode\n";
  WriteFile(out.path(), precious);
  const ChildExit done =
      testing::Run(Simrip({"record", "--scenario", "bounce", "--seconds", "1", "--out", out.path()}));
  EXPECT_EQ(done.code, 1);
  ExpectOneLineNaming(done.err, out.path().string());
  EXPECT_NE(done.err.find("exists"), std::string::npos) << done.err;
  ExpectUntouched(out.path(), precious);
}

TEST(CliRecordTest, RecordWritesAFinishedEpisodeOfTheAskedLength) {
  TempEpisodePath out("cli-record");
  const ChildExit done =
      testing::Run(Simrip({"record", "--scenario", "bounce", "--seconds", "2", "--out", out.path()}));
  ASSERT_EQ(done.code, 0) << done.err;
  EXPECT_EQ(done.err, "");
  EXPECT_NE(done.out.find("200 ticks"), std::string::npos) << done.out;
  const auto reader = OpenReader(out.path());
  EXPECT_EQ(reader->LatestTick(), 200);
  EXPECT_TRUE(reader->Finished());
  EXPECT_EQ(reader->meta().scenario, "bounce");
  EXPECT_EQ(reader->meta().seed, 1u);  // the documented default
  EXPECT_EQ(reader->Objects().size(), 6u);
  EXPECT_EQ(reader->Inputs(1, 200).size(), 200u);
}

TEST(CliRecordTest, AnOutPathInAMissingDirectoryFailsWithOneLine) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "simrip-no-such-dir-x9" / "e.db";
  const ChildExit done = testing::Run(Simrip({"record", "--scenario", "bounce", "--out", out}));
  EXPECT_EQ(done.code, 1);
  ExpectOneLineNaming(done.err, out.string());
  EXPECT_EQ(done.out, "");
}

TEST(CliRecordTest, SigintEndsALongRecordingWithAFinishedEpisode) {
  TempEpisodePath out("cli-record-sigint");
  ChildProcess record(Simrip({"record", "--scenario", "reference", "--seconds", "3600", "--out", out.path()}));
  // Interrupt once something is committed, well before the hour is recorded.
  ASSERT_TRUE(PollUntil(milliseconds(10000), [&] {
    if (!std::filesystem::exists(out.path())) return false;
    auto reader = EpisodeReader::Open(out.path());
    return reader && (*reader)->LatestTick() >= 100;
  }));
  record.Signal(SIGINT);
  const ChildExit done = record.Wait(kExitTimeout);
  EXPECT_FALSE(done.timed_out);
  EXPECT_EQ(done.code, 0) << done.err;
  const auto reader = OpenReader(out.path());
  EXPECT_TRUE(reader->Finished());
  const Tick latest = reader->LatestTick();
  EXPECT_GE(latest, 100);
  EXPECT_LT(latest, 360000);
  // What it prints is what the file holds.
  EXPECT_NE(done.out.find(": " + std::to_string(latest) + " ticks"), std::string::npos) << done.out;
  EXPECT_EQ(reader->Inputs(1, latest).size(), static_cast<std::size_t>(latest));
}

TEST(CliRecordTest, SecondsThatGiveNoWholeTickAreRefused) {
  for (const char* seconds : {"0.004", "nan", "1e300"}) {
    SCOPED_TRACE(seconds);
    TempEpisodePath out("cli-seconds");
    const ChildExit done = testing::Run(
        Simrip({"record", "--scenario", "bounce", "--seconds", seconds, "--out", out.path()}), milliseconds(3000));
    EXPECT_FALSE(done.timed_out) << "still recording after 3 s";
    EXPECT_EQ(done.code, 2) << done.out << done.err;
  }
}

//! Everything that determines an episode's content: every keyframe and the whole input log.
struct EpisodeContent {
  std::vector<std::pair<Tick, Bytes>> keyframes;
  std::vector<Bytes> inputs;
  bool operator==(const EpisodeContent&) const = default;
};

EpisodeContent ContentOf(const std::filesystem::path& path, Tick ticks) {
  const auto reader = OpenReader(path);
  EpisodeContent content;
  for (Tick tick = 0; tick <= ticks; tick += reader->meta().keyframe_period) {
    content.keyframes.push_back(reader->KeyframeAtOrBefore(tick).value());
  }
  content.inputs = reader->Inputs(1, ticks);
  return content;
}

void RecordWithBinary(const std::filesystem::path& out, const std::string& seed) {
  const ChildExit done = testing::Run(
      Simrip({"record", "--scenario", "bounce", "--seconds", "2", "--seed", seed, "--out", out}));
  ASSERT_EQ(done.code, 0) << done.err;
}

TEST(CliRecordTest, TheSameSeedGivesTheSameEpisodeAndAnotherSeedAnother) {
  TempEpisodePath first("cli-seed-a");
  TempEpisodePath second("cli-seed-b");
  TempEpisodePath other("cli-seed-c");
  ASSERT_NO_FATAL_FAILURE(RecordWithBinary(first.path(), "7"));
  ASSERT_NO_FATAL_FAILURE(RecordWithBinary(second.path(), "7"));
  ASSERT_NO_FATAL_FAILURE(RecordWithBinary(other.path(), "8"));
  const EpisodeContent a = ContentOf(first.path(), 200);
  ASSERT_EQ(a.keyframes.size(), 5u);  // ticks 0, 50, 100, 150, 200
  ASSERT_EQ(a.inputs.size(), 200u);
  const EpisodeContent b = ContentOf(second.path(), 200);
  EXPECT_TRUE(a.keyframes == b.keyframes) << "same seed, different keyframes";
  EXPECT_TRUE(a.inputs == b.inputs) << "same seed, different inputs";
  const EpisodeContent c = ContentOf(other.path(), 200);
  EXPECT_NE(a.inputs.front(), c.inputs.front()) << "the seed should place the balls differently";
  EXPECT_NE(a.keyframes.back(), c.keyframes.back());
}

// --- serve: files it must refuse ----------------------------------------------------------

//! `serve --db path` must fail with exit 1, one line naming the file, and the file as it was.
ChildExit ExpectServeRefuses(const std::filesystem::path& path) {
  const std::string before = std::filesystem::exists(path) ? FileBytes(path) : "";
  const ChildExit done = testing::Run(Simrip({"serve", "--db", path, "--port", "0"}));
  EXPECT_EQ(done.code, 1) << done.out << done.err;
  EXPECT_EQ(done.out.find("listening"), std::string::npos) << done.out;
  ExpectOneLineNaming(done.err, path.string());
  if (!before.empty()) ExpectUntouched(path, before);
  return done;
}

TEST(CliServeRefusesTest, AMissingFile) {
  TempEpisodePath missing("cli-missing");
  ExpectServeRefuses(missing.path());
  EXPECT_FALSE(std::filesystem::exists(missing.path())) << "serving is read-only: it must not create the file";
}

TEST(CliServeRefusesTest, ATextFile) {
  TempEpisodePath text("cli-text");
  WriteFile(text.path(), "x,y,z\n1,2,3\n");
  const ChildExit done = ExpectServeRefuses(text.path());
  EXPECT_NE(done.err.find("not an SQLite file"), std::string::npos) << done.err;
}

TEST(CliServeRefusesTest, TheFirstHalfOfARealEpisode) {
  TempEpisodePath whole("cli-whole");
  TempEpisodePath half("cli-half");
  ASSERT_NO_FATAL_FAILURE(RecordInProcess(whole.path(), "bounce", 200));
  const std::string bytes = FileBytes(whole.path());
  ASSERT_GT(bytes.size(), 8192u);
  WriteFile(half.path(), bytes.substr(0, bytes.size() / 2));
  // It does not open at all (rather than opening and failing per query): the header's page
  // count gives the truncation away before any table is read.
  const ChildExit done = ExpectServeRefuses(half.path());
  EXPECT_NE(done.err.find("truncated"), std::string::npos) << done.err;
}

TEST(CliServeRefusesTest, AnEpisodeFromANewerSchemaVersion) {
  TempEpisodePath newer("cli-newer");
  ASSERT_NO_FATAL_FAILURE(RecordInProcess(newer.path(), "bounce", 100));
  ASSERT_NO_FATAL_FAILURE(Sqlite(newer.path(), "PRAGMA user_version = 99"));
  const ChildExit done = ExpectServeRefuses(newer.path());
  EXPECT_NE(done.err.find("version 99"), std::string::npos) << done.err;
}

TEST(CliServeRefusesTest, APlainSqliteFileClaimingVersion99) {
  // Without SimRip's application id the version means nothing: it is simply not an episode.
  TempEpisodePath plain("cli-plain-v99");
  ASSERT_NO_FATAL_FAILURE(Sqlite(plain.path(), "CREATE TABLE t(x); PRAGMA user_version = 99"));
  const ChildExit done = ExpectServeRefuses(plain.path());
  EXPECT_NE(done.err.find("not an episode"), std::string::npos) << done.err;
}

TEST(CliServeRefusesTest, AnSqliteFileWithUnrelatedTables) {
  TempEpisodePath unrelated("cli-unrelated");
  ASSERT_NO_FATAL_FAILURE(Sqlite(unrelated.path(),
                                 "CREATE TABLE people(name TEXT); INSERT INTO people VALUES ('ada');"
                                 "CREATE TABLE episode(id INTEGER)"));
  const ChildExit done = ExpectServeRefuses(unrelated.path());
  EXPECT_NE(done.err.find("not an episode"), std::string::npos) << done.err;
}

// --- serve: a good episode over real HTTP -------------------------------------------------

class CliServeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_NO_FATAL_FAILURE(RecordInProcess(episode_.path(), "bounce", 200));
    bytes_ = FileBytes(episode_.path());
    server_ = std::make_unique<ChildProcess>(Simrip({"serve", "--db", episode_.path(), "--port", "0"}));
    const std::optional<std::string> line = server_->ReadLine(kStartTimeout);
    ASSERT_TRUE(line.has_value()) << "no listening line; " << server_->Wait(kExitTimeout).err;
    const auto port = ListeningPort(*line);
    ASSERT_TRUE(port.has_value()) << "not the contract's listening line: '" << *line << "'";
    port_ = *port;
  }

  //! GET that must get an answer (any status).
  testing::HttpReply Get(const std::string& target) {
    const auto reply = testing::HttpGet(port_, target);
    if (!reply) ADD_FAILURE() << target << ": " << reply.error();
    return reply.value_or(testing::HttpReply{});
  }

  //! SIGINT ends the server with status 0, silently, leaving the episode file as it was.
  void ExpectCleanStop() {
    server_->Signal(SIGINT);
    const ChildExit done = server_->Wait(kExitTimeout);
    EXPECT_FALSE(done.timed_out) << "SIGINT did not stop the server";
    EXPECT_EQ(done.code, 0) << done.err;
    EXPECT_EQ(done.err, "");
    ExpectUntouched(episode_.path(), bytes_);
  }

  TempEpisodePath episode_{"cli-serve"};
  std::string bytes_;
  std::unique_ptr<ChildProcess> server_;
  std::uint16_t port_ = 0;
};

TEST_F(CliServeTest, AnswersHealthAndObjectsAsTheHandlerDoesOverTheSameFile) {
  const testing::HttpReply health = Get("/v1/health");
  ASSERT_EQ(health.status, 200) << health.body;
  EXPECT_EQ(ContentType(health), "application/json");
  const auto reader = OpenReader(episode_.path());
  EXPECT_EQ(JsonOf(health), (json{{"status", "ok"},
                                  {"episode", reader->meta().episode_id},
                                  {"t_latest", 2.0},
                                  {"recording", false}}));

  const testing::HttpReply object = Get("/v1/objects/o3?t=1.55");
  ASSERT_EQ(object.status, 200) << object.body;
  EXPECT_EQ(JsonOf(object)["tick"], 155);
  // Over the wire, byte for byte what the handler answers in-process over the same file.
  const auto queries = EpisodeQueries::Open(episode_.path()).value();
  EXPECT_EQ(object.body, Handle(Request{"GET", "/v1/objects/o3?t=1.55", ""}, *queries).body);
  ExpectCleanStop();
}

TEST_F(CliServeTest, ErrorsArriveAsJsonWithTheirStatus) {
  const testing::HttpReply unknown = Get("/v1/teapot");
  EXPECT_EQ(unknown.status, 404);
  EXPECT_EQ(ContentType(unknown), "application/json");
  EXPECT_EQ(JsonOf(unknown)["error"]["code"], "not_found");

  const testing::HttpReply malformed = Get("/v1/objects/o1?t=1.5.2");
  EXPECT_EQ(malformed.status, 400);
  EXPECT_EQ(ContentType(malformed), "application/json");
  EXPECT_EQ(JsonOf(malformed)["error"]["code"], "bad_request");
  EXPECT_NE(JsonOf(malformed)["error"]["message"].get<std::string>().find("t=1.5.2"), std::string::npos);

  const testing::HttpReply late = Get("/v1/objects/o1?t=2.5");
  EXPECT_EQ(late.status, 416);
  EXPECT_EQ(JsonOf(late)["error"]["code"], "after_latest");
  ExpectCleanStop();
}

TEST_F(CliServeTest, AHugeHeaderGets431AndTheServerCarriesOn) {
  const std::string request = "GET /v1/health HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Padding: " +
                              std::string(64 * 1024, 'a') + "\r\n\r\n";
  const auto refused = testing::HttpExchange(port_, request);
  // What happens: an answer, not a dropped connection, and the connection is then closed.
  ASSERT_TRUE(refused.has_value()) << refused.error();
  EXPECT_EQ(refused->status, 431);
  EXPECT_FALSE(refused->keep_alive);
  EXPECT_EQ(JsonOf(*refused)["error"]["code"], "header_too_large");

  EXPECT_EQ(Get("/v1/health").status, 200);
  ExpectCleanStop();
}

TEST_F(CliServeTest, ASecondServerOnTheSamePortFailsWithOneLine) {
  const ChildExit done = testing::Run(
      Simrip({"serve", "--db", episode_.path(), "--port", std::to_string(port_)}), kExitTimeout);
  EXPECT_EQ(done.code, 1) << done.out;
  EXPECT_EQ(done.out, "");
  EXPECT_EQ(std::count(done.err.begin(), done.err.end(), '\n'), 1) << done.err;
  EXPECT_EQ(Get("/v1/health").status, 200) << "the first server must be unaffected";
  ExpectCleanStop();
}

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
      if (line->find("/v1/world") != std::string::npos) break;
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
  const bool reported = PollUntil(milliseconds(2000), [&] {
    const std::optional<json> health = Health();
    return health && (*health)["recording"] == false;
  });
  EXPECT_TRUE(reported) << "the episode file is finished but /v1/health still says recording: true";
  EXPECT_EQ(Health().value_or(json{})["t_latest"], 1.0);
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

}  // namespace
}  // namespace simrip
