// A recorder killed with SIGKILL at any moment leaves a file that opens, passes
// integrity_check, and replays exactly every tick it had committed.
#include <csignal>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>

#include <gtest/gtest.h>
#include <sqlite3.h>

#include "query/state_reconstructor.hpp"
#include "tests/recorded_episode.hpp"

extern char** environ;

namespace simrip {
namespace {

constexpr std::uint64_t kSeed = 21;

pid_t StartRecorder(const std::filesystem::path& out) {
  const std::string path = out.string();
  const char* argv[] = {SIMRIP_EXECUTABLE, "record", "--scenario", "reference", "--seed", "21",
                        "--seconds", "3600", "--out", path.c_str(), nullptr};
  pid_t pid = 0;
  if (posix_spawn(&pid, SIMRIP_EXECUTABLE, nullptr, nullptr, const_cast<char**>(argv), environ) != 0) return -1;
  return pid;
}

Tick CommittedTick(const std::filesystem::path& path) {
  auto reader = EpisodeReader::Open(path);
  return reader ? (*reader)->LatestTick() : -1;
}

std::string IntegrityCheck(const std::filesystem::path& path) {
  sqlite3* db = nullptr;
  sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* statement = nullptr;
  sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &statement, nullptr);
  std::string result = sqlite3_step(statement) == SQLITE_ROW
                           ? reinterpret_cast<const char*>(sqlite3_column_text(statement, 0))
                           : sqlite3_errmsg(db);
  sqlite3_finalize(statement);
  sqlite3_close(db);
  return result;
}

class CrashSafetyTest : public ::testing::TestWithParam<Tick> {
 protected:
  static void SetUpTestSuite() {
    reference_path_ = new testing::TempEpisodePath("crash-reference");
    live_ = new testing::LiveEpisode(
        testing::RecordScenarioWithLiveStates(reference_path_->path(), "reference", kSeed, 6000));
  }
  static void TearDownTestSuite() {
    delete live_;
    delete reference_path_;
  }
  static testing::TempEpisodePath* reference_path_;
  static testing::LiveEpisode* live_;
};
testing::TempEpisodePath* CrashSafetyTest::reference_path_ = nullptr;
testing::LiveEpisode* CrashSafetyTest::live_ = nullptr;

TEST_P(CrashSafetyTest, AKilledRecorderLeavesEveryCommittedTickReplayable) {
  const Tick kill_after = GetParam();
  testing::TempEpisodePath path("crash");
  const pid_t child = StartRecorder(path.path());
  ASSERT_GT(child, 0);
  // Kill once the file holds at least `kill_after` committed ticks (0: as soon as it exists).
  int status = 0;
  while (!std::filesystem::exists(path.path()) || CommittedTick(path.path()) < kill_after) {
    ASSERT_EQ(waitpid(child, &status, WNOHANG), 0) << "the recorder ended by itself";
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  kill(child, SIGKILL);
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));

  EXPECT_EQ(IntegrityCheck(path.path()), "ok");
  auto reader = EpisodeReader::Open(path.path());
  ASSERT_TRUE(reader.has_value()) << reader.error().message;
  const Tick committed = (*reader)->LatestTick();
  EXPECT_GE(committed, kill_after);
  EXPECT_FALSE((*reader)->Finished());
  ASSERT_LE(committed, 6000) << "the recorder outran the reference recording";
  StateReconstructor reconstructor(std::move(*reader), WorldModel{});
  for (Tick tick = 0; tick <= committed; ++tick) {
    ASSERT_EQ(EncodeState(reconstructor.StateAt(tick)), live_->states[tick]) << "tick " << tick;
  }
}

INSTANTIATE_TEST_SUITE_P(AtSeveralPoints, CrashSafetyTest, ::testing::Values(0, 100, 1000, 2500, 4000));

}  // namespace
}  // namespace simrip
