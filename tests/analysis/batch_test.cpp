// SimRip tests — analysis/batch: the same bytes whatever the number of workers; bad files
// reported and passed over while the others are answered; progress as plain lines.
#include "analysis/batch.hpp"

#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "analysis/answer_writer.hpp"
#include "tests/analysis/analysis_support.hpp"

namespace simrip {
namespace {

using analysis_testing::Library;
using analysis_testing::Queries;
using analysis_testing::TempFolder;

//! The library's episodes, a file cut short and a file that is no episode, in one folder.
class BatchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* name : {"b.db", "r.db", "g.db", "g.truth.db"}) {
      std::filesystem::copy_file(Library() / name, folder_.path() / name);
    }
    analysis_testing::WriteFile(folder_.path() / "cut.db",
                                analysis_testing::FileBytes(Library() / "r.db").substr(0, 3000));
    analysis_testing::WriteFile(folder_.path() / "notes.txt", "not an episode\n");
  }

  struct Run {
    std::string out;
    std::string err;
    BatchTally tally;
  };

  Run Analyze(std::string_view format, std::size_t jobs) {
    const std::vector<std::filesystem::path> paths = {folder_.path()};
    const EpisodeFileList list = ListEpisodeFiles(paths);
    std::ostringstream out, err;
    Progress progress(err, false, list.files.size(), std::chrono::milliseconds(0));
    const auto writer = MakeAnswerWriter(format, out, queries_);
    writer->Begin();
    const BatchTally tally = RunBatch(list.files, queries_, jobs, [&](const EpisodeAnswers& a) { writer->Write(a); },
                                      progress);
    return {out.str(), err.str(), tally};
  }

  TempFolder folder_{"simrip-batch"};
  std::vector<AnalysisQuery> queries_ = Queries(analysis_testing::kMixedQueries);
};

TEST_F(BatchTest, OneWorkerAndThreeWriteTheSameBytes) {
  for (const std::string_view format : {kJsonlFormat, kCsvFormat}) {
    const Run one = Analyze(format, 1);
    const Run three = Analyze(format, 3);
    EXPECT_EQ(one.out, three.out) << format;
    EXPECT_GT(one.out.size(), 1000u);
  }
}

TEST_F(BatchTest, ReportsAndPassesOverBadFilesAndAnswersTheOthers) {
  const Run run = Analyze(kJsonlFormat, 2);
  EXPECT_EQ(run.tally.answered, 3u);
  EXPECT_EQ(run.tally.failed, 1u);
  EXPECT_EQ(run.tally.passed_over, 1u);
  std::istringstream lines(run.out);
  std::vector<std::string> files;
  std::size_t count = 0;
  for (std::string line; std::getline(lines, line); ++count) {
    const auto json = nlohmann::json::parse(line);
    EXPECT_EQ(json["query"], count % queries_.size());
    if (json["query"] == 0) files.push_back(std::filesystem::path(json["file"].get<std::string>()).filename());
  }
  EXPECT_EQ(count, 3 * queries_.size());
  EXPECT_EQ(files, (std::vector<std::string>{"b.db", "g.db", "r.db"}));
  const std::string cut = "skipped " + (folder_.path() / "cut.db").string() + ": ";
  const std::string notes = "skipped " + (folder_.path() / "notes.txt").string() + ": ";
  EXPECT_NE(run.err.find(cut), std::string::npos) << run.err;
  EXPECT_NE(run.err.find(notes), std::string::npos) << run.err;
  EXPECT_LT(run.err.find(cut), run.err.find(notes)) << "notes come in file order";
}

TEST_F(BatchTest, ShowsProgressAsPlainLines) {
  const Run run = Analyze(kCsvFormat, 1);
  static const std::regex kProgressLine(R"(analyze: [0-5]/5 episodes, [01] failed)");
  std::istringstream lines(run.err);
  std::size_t progress_lines = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.starts_with("skipped ")) continue;
    EXPECT_TRUE(std::regex_match(line, kProgressLine)) << line;
    progress_lines += 1;
  }
  EXPECT_GE(progress_lines, 2u);
  EXPECT_TRUE(run.err.ends_with("analyze: 5/5 episodes, 1 failed\n")) << run.err;
}

}  // namespace
}  // namespace simrip
