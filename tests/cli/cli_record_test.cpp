// SimRip tests — `simrip` usage, `scenarios` and `record`, from outside: exit statuses, messages, the files written.
#include "tests/cli/cli_support.hpp"

#include "plant/scenarios/scene_file.hpp"
#include "plant/truth_log.hpp"
#include "tabletop/scenario_registry.hpp"

namespace simrip {
namespace {

using namespace cli_testing;  // NOLINT: the shared helpers of these tests

// --- usage and listing --------------------------------------------------------------------

TEST(CliUsageTest, ScenariosListsEachBuiltInScenarioWithItsDescription) {
  const ChildExit done = testing::Run(Simrip({"scenarios"}));
  EXPECT_EQ(done.code, 0) << done.err;
  EXPECT_EQ(done.err, "");
  std::istringstream lines(done.out);
  std::vector<std::string> listed;
  for (std::string line; std::getline(lines, line);) listed.push_back(line);
  const std::vector<std::string> names = {"reference",   "bounce",    "leave_return", "drag",  "roll_out",
                                          "look_around", "occlusion", "weigh",        "crowd", "user_moves",
                                          "glance_and_drag", "grounding"};
  ASSERT_EQ(listed.size(), names.size()) << done.out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_TRUE(listed[i].starts_with(names[i] + " ")) << listed[i];
    const auto& info = ScenarioCatalog()[i].info;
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

// --- record --scene ------------------------------------------------------------------------

constexpr const char* kTwoTokens = R"({
  "name": "two_tokens",
  "seconds": 1,
  "objects": [
    {"name": "red ball", "shape": "ball", "size": 0.06, "color": "red", "mass": 0.05, "position": [0.0, 0.1]},
    {"name": "blue block", "shape": "block", "size": 0.05, "color": [40, 60, 220], "mass": 0.2, "position": [-0.1, -0.1]}
  ]
})";

//! The scene JSON the truth file beside `episode` keeps ("" when none).
std::string TrueScene(const std::filesystem::path& episode) { return SceneInTruth(TruthPathFor(episode)).value_or(""); }

TEST(CliRecordSceneTest, ASceneFileIsRecordedAndItsTrueLayoutIsKeptInTheTruthFileNotTheEpisode) {
  TempFolder folder("cli-scene");
  const std::filesystem::path scene = folder.path() / "tokens.json";
  WriteFile(scene, kTwoTokens);
  const std::filesystem::path out = folder.path() / "tokens.db";
  const ChildExit done = testing::Run(Simrip({"record", "--scene", scene.string(), "--out", out.string()}));
  ASSERT_EQ(done.code, 0) << done.err;
  EXPECT_NE(done.out.find("100 ticks"), std::string::npos) << "the scene's own length, 1 s: " << done.out;
  const auto reader = OpenReader(out);
  EXPECT_EQ(reader->meta().scenario, "two_tokens");
  EXPECT_EQ(reader->meta().scene_file, "tokens.json");
  // The episode holds only what the robot knew: names, masses and positions are the truth's.
  EXPECT_EQ(reader->meta().scene, "");
  const json stored = json::parse(TrueScene(out));
  ASSERT_EQ(stored["objects"].size(), 2u);
  EXPECT_EQ(stored["objects"][1]["mass"], 0.2);
  // The kept scene is itself a scene file: recording it again gives the same tabletop.
  WriteFile(folder.path() / "again.json", TrueScene(out));
  const ChildExit again = testing::Run(
      Simrip({"record", "--scene", (folder.path() / "again.json").string(), "--out", (folder.path() / "again.db").string()}));
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(TrueScene(folder.path() / "again.db"), TrueScene(out));
}

TEST(CliRecordSceneTest, ABadSceneFileIsBadUsageNamingTheFieldAndNothingIsWritten) {
  TempFolder folder("cli-scene-bad");
  const std::filesystem::path scene = folder.path() / "pink.json";
  std::string text = kTwoTokens;
  text.replace(text.find("\"red\""), 5, "\"pink\"");
  WriteFile(scene, text);
  const std::filesystem::path out = folder.path() / "pink.db";
  const ChildExit done = testing::Run(Simrip({"record", "--scene", scene.string(), "--out", out.string()}));
  EXPECT_EQ(done.code, 2);
  ExpectOneLineNaming(done.err, "objects[0].color");
  EXPECT_NE(done.err.find("pink.json"), std::string::npos) << done.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  const ChildExit demo = testing::Run(Simrip({"demo", "--port", "0", "--scene", scene.string()}));
  EXPECT_EQ(demo.code, 2);
  ExpectOneLineNaming(demo.err, "objects[0].color");
}

TEST(CliRecordSceneTest, ReplayRecordsTheEpisodeAgainFromItsSceneSeedAndCommandLog) {
  TempFolder folder("cli-replay");
  WriteFile(folder.path() / "tokens.json", kTwoTokens);
  const std::filesystem::path out = folder.path() / "tokens.db";
  ASSERT_EQ(testing::Run(Simrip({"record", "--scene", (folder.path() / "tokens.json").string(), "--seed", "5",
                                 "--out", out.string()})).code, 0);
  const std::filesystem::path again = folder.path() / "again.db";
  const ChildExit done = testing::Run(Simrip({"record", "--replay", out.string(), "--out", again.string()}));
  ASSERT_EQ(done.code, 0) << done.err;
  const auto original = OpenReader(out);
  const auto replayed = OpenReader(again);
  EXPECT_EQ(replayed->meta().seed, 5u);
  EXPECT_EQ(TrueScene(again), TrueScene(out));
  EXPECT_EQ(replayed->meta().scene_file, "tokens.json");
  ASSERT_EQ(replayed->LatestTick(), original->LatestTick());
  EXPECT_EQ(replayed->Inputs(1, 100), original->Inputs(1, 100));
  EXPECT_EQ(replayed->Events(0, 100), original->Events(0, 100));

  const ChildExit seeded = testing::Run(
      Simrip({"record", "--replay", out.string(), "--seed", "2", "--out", (folder.path() / "x.db").string()}));
  EXPECT_EQ(seeded.code, 2) << "the replay's seed is the episode's own";
  const ChildExit missing = testing::Run(
      Simrip({"record", "--replay", (folder.path() / "none.db").string(), "--out", (folder.path() / "y.db").string()}));
  EXPECT_EQ(missing.code, 2);
  ExpectOneLineNaming(missing.err, "none.db");
  // A scene file's layout is in the truth file only: without it there is nothing to re-run.
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(TruthPathFor(out).string() + suffix);
  const ChildExit no_truth = testing::Run(
      Simrip({"record", "--replay", out.string(), "--out", (folder.path() / "z.db").string()}));
  EXPECT_EQ(no_truth.code, 2);
  ExpectOneLineNaming(no_truth.err, "tokens.truth.db");
  EXPECT_FALSE(std::filesystem::exists(folder.path() / "y.db"));
}

TEST(CliRecordSceneTest, SceneAndScenarioTogetherOrNeitherAreBadUsage) {
  TempFolder folder("cli-scene-usage");
  WriteFile(folder.path() / "s.json", kTwoTokens);
  const std::filesystem::path out = folder.path() / "s.db";
  const ChildExit both = testing::Run(Simrip(
      {"record", "--scene", (folder.path() / "s.json").string(), "--scenario", "bounce", "--out", out.string()}));
  EXPECT_EQ(both.code, 2) << both.err;
  const ChildExit neither = testing::Run(Simrip({"record", "--out", out.string()}));
  EXPECT_EQ(neither.code, 2) << neither.err;
  EXPECT_NE(neither.err.find("--scene"), std::string::npos) << neither.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliRecordSceneTest, ABuiltInScenePrintedAndRecordedFromTheFileGivesTheBuiltInsEpisode) {
  TempFolder folder("cli-scene-builtin");
  const ChildExit printed = testing::Run(Simrip({"scenarios", "--scene", "drag", "--seed", "4"}));
  ASSERT_EQ(printed.code, 0) << printed.err;
  EXPECT_EQ(printed.out, SceneToJson(*BuiltInScene("drag", 4)) + "\n");
  WriteFile(folder.path() / "drag4.json", printed.out);
  const std::filesystem::path from_file = folder.path() / "from_file.db";
  const std::filesystem::path built_in = folder.path() / "built_in.db";
  ASSERT_EQ(testing::Run(Simrip({"record", "--scene", (folder.path() / "drag4.json").string(), "--seed", "4",
                                 "--seconds", "1", "--out", from_file.string()}))
                .code,
            0);
  ASSERT_EQ(testing::Run(Simrip({"record", "--scenario", "drag", "--seed", "4", "--seconds", "1", "--out",
                                 built_in.string()}))
                .code,
            0);
  // One way to describe a tabletop: the file runs exactly the built-in's episode.
  EXPECT_TRUE(ContentOf(from_file, 100) == ContentOf(built_in, 100));
  EXPECT_EQ(TrueScene(from_file), TrueScene(built_in));
  EXPECT_NE(TrueScene(built_in), "");
  EXPECT_EQ(OpenReader(built_in)->meta().scene_file, "");

  const ChildExit scripted = testing::Run(Simrip({"scenarios", "--scene", "bounce"}));
  EXPECT_EQ(scripted.code, 2);
  ExpectOneLineNaming(scripted.err, "glance_and_drag");
}

}  // namespace
}  // namespace simrip
