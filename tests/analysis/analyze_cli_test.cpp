// SimRip tests — `simrip analyze` run as a child process over a folder: exit statuses, output
// on stdout or in a file, notes and progress on stderr.
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/analysis/analysis_support.hpp"
#include "tests/cli/child_process.hpp"

namespace simrip {
namespace {

using analysis_testing::Library;
using analysis_testing::TempFolder;
using testing::ChildExit;

constexpr std::chrono::milliseconds kTimeout(60000);

ChildExit Simrip(std::vector<std::string> args) {
  args.insert(args.begin(), SIMRIP_EXECUTABLE);
  return testing::Run(args, kTimeout);
}

std::size_t Lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

class AnalyzeCli : public ::testing::Test {
 protected:
  void SetUp() override {
    Library();
    analysis_testing::WriteFile(queries_, analysis_testing::kMixedQueries);
  }
  TempFolder folder_{"simrip-analyze-cli"};
  std::filesystem::path queries_ = folder_.path() / "queries.jsonl";
};

TEST_F(AnalyzeCli, AnswersAFolderOnStdout) {
  const ChildExit run = Simrip({"analyze", "--queries", queries_, "--jobs", "2", Library()});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(Lines(run.out), 3u * 7u);
  std::istringstream lines(run.out);
  std::string first;
  std::getline(lines, first);
  const auto json = nlohmann::json::parse(first);
  EXPECT_EQ(json["file"], (Library() / "b.db").string());
  EXPECT_EQ(json["name"], "o1 at 1.5");
  EXPECT_EQ(json["status"], 200);
  EXPECT_EQ(json["answer"]["id"], "o1");
  EXPECT_NE(run.err.find("skipped " + (Library() / "g.truth.db").string()), std::string::npos) << run.err;
  EXPECT_TRUE(run.err.ends_with("analyze: 3/3 episodes, 0 failed\n")) << run.err;
}

TEST_F(AnalyzeCli, WritesCsvToAFile) {
  const auto out = folder_.path() / "answers.csv";
  const ChildExit run = Simrip({"analyze", "--queries", queries_, "--format", "csv", "--out", out, Library()});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(run.out, "");
  const std::string csv = analysis_testing::FileBytes(out);
  EXPECT_TRUE(csv.starts_with("episode,file,query,name,status,row,error.code,error.message,object.t,")) << csv.substr(0, 200);
  EXPECT_GT(Lines(csv), 3u * 7u);
}

TEST_F(AnalyzeCli, FailsWithStatusOneForABadFileButAnswersTheRest) {
  const auto cut = folder_.path() / "cut.db";
  analysis_testing::WriteFile(cut, analysis_testing::FileBytes(Library() / "b.db").substr(0, 3000));
  const auto missing = folder_.path() / "missing.db";
  const ChildExit run = Simrip({"analyze", "--queries", queries_, cut, Library() / "r.db", missing});
  EXPECT_EQ(run.code, 1) << run.err;
  EXPECT_EQ(Lines(run.out), 7u);
  EXPECT_NE(run.err.find("skipped " + cut.string() + ": "), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("skipped " + missing.string() + ": no such episode file"), std::string::npos) << run.err;
  EXPECT_TRUE(run.err.ends_with("analyze: 3/3 episodes, 2 failed\n")) << run.err;
}

TEST_F(AnalyzeCli, RefusesBadQueryLinesBeforeRunning) {
  analysis_testing::WriteFile(queries_, "{\"query\":\"world\"}\n\n{\"query\":\"track\"}\n");
  const ChildExit run = Simrip({"analyze", "--queries", queries_, Library()});
  EXPECT_EQ(run.code, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err, "simrip analyze: " + queries_.string() + ":3: \"object\" is required for a track query\n");
}

TEST_F(AnalyzeCli, RefusesBadUsage) {
  EXPECT_EQ(Simrip({"analyze", Library()}).code, 2) << "--queries is required";
  EXPECT_EQ(Simrip({"analyze", "--queries", queries_}).code, 2) << "an episode is required";
  EXPECT_EQ(Simrip({"analyze", "--queries", queries_, "--format", "xml", Library()}).code, 2);
  EXPECT_EQ(Simrip({"analyze", "--queries", queries_, "--jobs", "0", Library()}).code, 2);
  const ChildExit help = Simrip({"analyze", "--help"});
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("--queries"), std::string::npos);
}

}  // namespace
}  // namespace simrip
