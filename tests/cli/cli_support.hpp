// SimRip tests — what the command-line tests share: spawning `simrip`, reading its output,
// checking the files it must write or leave alone.
#pragma once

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
#include "tabletop/scenario_recording.hpp"
#include "server/handler.hpp"
#include "tests/cli/child_process.hpp"
#include "tests/cli/http_client.hpp"
#include "tests/recorded_episode.hpp"
#include "tabletop/scenario_registry.hpp"


namespace simrip::cli_testing {


using nlohmann::json;
using std::chrono::milliseconds;
using testing::ChildExit;
using testing::ChildProcess;
using testing::TempEpisodePath;
using testing::TempFolder;

// Generous bounds: they only matter when something is broken, and then the test fails.
constexpr milliseconds kStartTimeout{10000};
constexpr milliseconds kExitTimeout{10000};

inline std::vector<std::string> Simrip(std::vector<std::string> args) {
  args.insert(args.begin(), SIMRIP_EXECUTABLE);
  return args;
}

inline std::string FileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

inline void WriteFile(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

//! The whole contract for a refusal: a single line on stderr that names the file.
inline void ExpectOneLineNaming(const std::string& err, const std::string& part) {
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_TRUE(err.ends_with("\n")) << err;
  EXPECT_NE(err.find(part), std::string::npos) << "stderr should name '" << part << "': " << err;
}

//! The file still holds `bytes`, and no SQLite journal or WAL was left beside it.
inline void ExpectUntouched(const std::filesystem::path& path, const std::string& bytes) {
  EXPECT_EQ(FileBytes(path), bytes) << path << " was modified";
  for (const char* suffix : {"-wal", "-shm", "-journal"}) {
    EXPECT_FALSE(std::filesystem::exists(path.string() + suffix)) << path << suffix << " was created";
  }
}

//! The port from the contract's `listening on http://127.0.0.1:PORT`, if that is the line.
inline std::optional<std::uint16_t> ListeningPort(const std::string& line) {
  static const std::regex kListening(R"(listening on http://127\.0\.0\.1:([0-9]{1,5}))");
  std::smatch match;
  if (!std::regex_match(line, match, kListening)) return std::nullopt;
  const int port = std::stoi(match[1]);
  if (port <= 0 || port > 65535) return std::nullopt;
  return static_cast<std::uint16_t>(port);
}

//! Records `scenario` in-process, as `simrip record` would, so server tests need no spawn to set up.
inline void RecordInProcess(const std::filesystem::path& path, const std::string& scenario, Tick ticks) {
  RecordingPlan plan;
  plan.scenario = scenario;
  plan.ticks = ticks;
  const std::atomic<bool> never{false};
  const auto recorded = RecordScenario(plan, path, never);
  ASSERT_TRUE(recorded.has_value()) << recorded.error().message;
  ASSERT_EQ(*recorded, ticks);
}


//! Runs SQL on a file through the C API, creating the file if needed.
inline void Sqlite(const std::filesystem::path& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* error = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error);
  const std::string message = error != nullptr ? error : "";
  sqlite3_free(error);
  sqlite3_close(db);
  ASSERT_EQ(rc, SQLITE_OK) << message;
}

inline json JsonOf(const testing::HttpReply& reply) { return json::parse(reply.body); }

inline std::string ContentType(const testing::HttpReply& reply) {
  const auto found = reply.headers.find("content-type");
  return found == reply.headers.end() ? "(none)" : found->second;
}

inline std::unique_ptr<EpisodeReader> OpenReader(const std::filesystem::path& path) {
  auto reader = EpisodeReader::Open(path);
  if (!reader) throw std::runtime_error(reader.error().message);
  return std::move(*reader);
}

//! Asks until `done` holds, sleeping briefly between tries; false if `timeout` passes first.
template <typename Done>
inline bool PollUntil(milliseconds timeout, Done done) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(milliseconds(20));
  }
  return true;
}

}  // namespace simrip::cli_testing
