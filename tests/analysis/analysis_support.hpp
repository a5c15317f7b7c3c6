// SimRip tests — what the analysis tests share: a temporary folder, a small library of
// recorded episodes, and queries parsed from text.
#pragma once

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>


#include <gtest/gtest.h>

#include "analysis/query_file.hpp"
#include "tabletop/scenario_recording.hpp"
#include "tests/recorded_episode.hpp"

namespace simrip::analysis_testing {

using testing::TempFolder;

//! Records `ticks` ticks of the built-in `scenario` into `out`, as `simrip record` would (a
//! tabletop also writes its ground truth beside it).
inline void Record(const std::filesystem::path& out, const std::string& scenario, std::uint64_t seed, Tick ticks) {
  RecordingPlan plan;
  plan.scenario = scenario;
  plan.seed = seed;
  plan.ticks = ticks;
  const std::atomic<bool> never{false};
  const auto recorded = RecordScenario(plan, out, never);
  if (!recorded) throw std::runtime_error(recorded.error().message);
}

//! A folder recorded once per test program: bounce (b.db, 2 s), reference (r.db, 2 s) and the
//! tabletop glance_and_drag (g.db with g.truth.db, 3 s: it has a user to ask relations of).
inline const std::filesystem::path& Library() {
  static TempFolder folder("simrip-analysis-library");
  static const bool recorded = [] {
    Record(folder.path() / "b.db", "bounce", 1, 200);
    Record(folder.path() / "r.db", "reference", 2, 200);
    Record(folder.path() / "g.db", "glance_and_drag", 1, 300);
    return true;
  }();
  EXPECT_TRUE(recorded);
  return folder.path();
}

//! The queries of `text`, a query file's contents; fails the test on a bad line.
inline std::vector<AnalysisQuery> Queries(const std::string& text) {
  std::istringstream in(text);
  auto queries = ReadQueries(in, "queries.jsonl");
  if (!queries) {
    ADD_FAILURE() << queries.error().front();
    return {};
  }
  return std::move(*queries);
}

inline std::string FileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

inline void WriteFile(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

//! A query file of every kind, valid over the library's episodes.
inline constexpr const char* kMixedQueries =
    R"(# every kind once
{"query":"object","object":"o1","t":1.5,"name":"o1 at 1.5"}
{"query":"track","object":"o1","from":0,"to":1,"step":0.5}
{"query":"relations","t":2,"viewer":"user","relation":"left_of","ref":"viewer"}

{"query":"events","type":"collided"}
{"query":"world","t":"latest"}
{"query":"simulate","t":1,"horizon":0.2,"changes":[{"action":"push","object":"o1","velocity":[0.3,0,0]}]}
{"query":"object","object":"o99","t":1,"name":"never there"}
)";

}  // namespace simrip::analysis_testing
