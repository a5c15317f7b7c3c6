// SimRip tests — `simrip serve` from outside: the files it must refuse, and real HTTP to a good episode.
#include "tests/cli/cli_support.hpp"

namespace simrip {
namespace {

using namespace cli_testing;  // NOLINT: the shared helpers of these tests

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
                                  {"recording", false},
                                  {"episodes", 1}}));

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

// --- serve: a folder of episodes ----------------------------------------------------------

TEST(CliServeLibraryTest, AFolderOfEpisodesIsServedEachAnsweringForItselfAndUnknownIdsAre404) {
  TempFolder folder("cli-library");
  ASSERT_NO_FATAL_FAILURE(RecordInProcess(folder.path() / "short.db", "bounce", 100));
  ASSERT_NO_FATAL_FAILURE(RecordInProcess(folder.path() / "long.db", "reference", 300));
  WriteFile(folder.path() / "notes.txt", "a note kept beside the episodes, not an episode\n");
  const std::string short_id = OpenReader(folder.path() / "short.db")->meta().episode_id;
  const std::string long_id = OpenReader(folder.path() / "long.db")->meta().episode_id;

  ChildProcess server(Simrip({"serve", folder.path().string(), "--port", "0"}));
  const std::optional<std::string> line = server.ReadLine(kStartTimeout);
  ASSERT_TRUE(line.has_value()) << server.Wait(kExitTimeout).err;
  const std::optional<std::uint16_t> port = ListeningPort(*line);
  ASSERT_TRUE(port.has_value()) << *line;
  const auto get = [&](const std::string& target) {
    const auto reply = testing::HttpGet(*port, target);
    if (!reply) ADD_FAILURE() << target << ": " << reply.error();
    return reply.value_or(testing::HttpReply{});
  };

  const json listed = JsonOf(get("/v1/episodes"));
  ASSERT_EQ(listed["episodes"].size(), 2u) << listed.dump();
  for (const json& episode : listed["episodes"]) {
    const bool is_short = episode["id"] == short_id;
    EXPECT_TRUE(is_short || episode["id"] == long_id) << episode.dump();
    EXPECT_EQ(episode["t_latest"], is_short ? 1.0 : 3.0);
    EXPECT_EQ(episode["scenario"], is_short ? "bounce" : "reference");
    EXPECT_EQ(episode["size_bytes"], std::filesystem::file_size(folder.path() / (is_short ? "short.db" : "long.db")));
    EXPECT_EQ(episode["object_count"], OpenReader(folder.path() / (is_short ? "short.db" : "long.db"))->Objects().size());
  }
  // Each episode answers from its own history: t=2 is past the short one's end.
  EXPECT_EQ(get("/v1/objects?t=2&episode=" + short_id).status, 416);
  EXPECT_EQ(get("/v1/objects?t=2&episode=" + long_id).status, 200);
  EXPECT_EQ(JsonOf(get("/v1/health?episode=" + short_id))["episode"], short_id);
  const testing::HttpReply unknown = get("/v1/world?t=0&episode=no-such-episode");
  EXPECT_EQ(unknown.status, 404);
  EXPECT_EQ(JsonOf(unknown)["error"]["code"], "unknown_episode");

  server.Signal(SIGINT);
  const ChildExit done = server.Wait(kExitTimeout);
  EXPECT_EQ(done.code, 0) << done.err;
  // The file that is not an episode was skipped, and said so.
  EXPECT_NE(done.err.find("notes.txt"), std::string::npos) << done.err;
}

TEST(CliServeLibraryTest, NoPathIsBadUsageAndAFolderWithoutEpisodesFails) {
  const ChildExit bare = testing::Run(Simrip({"serve", "--port", "0"}));
  EXPECT_EQ(bare.code, 2) << bare.err;
  TempFolder empty("cli-library-empty");
  const ChildExit done = testing::Run(Simrip({"serve", empty.path().string(), "--port", "0"}));
  EXPECT_EQ(done.code, 1);
  ExpectOneLineNaming(done.err, empty.path().string());
}

}  // namespace
}  // namespace simrip
