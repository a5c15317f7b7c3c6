// SimRip tests — analysis/jsonl_writer: the exact lines for known answers.
#include "analysis/jsonl_writer.hpp"

#include <sstream>

#include <gtest/gtest.h>

#include "tests/analysis/writer_fixture.hpp"

namespace simrip {
namespace {

TEST(JsonlWriter, WritesALinePerQueryWithTheAnswerAsSent) {
  const std::vector<AnalysisQuery> queries = analysis_testing::WriterQueries();
  std::ostringstream out;
  JsonlWriter writer(out, queries);
  writer.Begin();
  writer.Write(analysis_testing::WriterAnswers());
  EXPECT_EQ(out.str(),
            R"({"episode":"bounce-s1","file":"library/b.db","query":0,"name":"hits, all","status":200,"answer":{"events":[{"object":"o1","other":"o6","t":0.55,"tick":55,"type":"collided"},{"object":"o4","other":"o5","t":0.62,"tick":62,"type":"collided"}]}}
{"episode":"bounce-s1","file":"library/b.db","query":1,"name":null,"status":404,"answer":{"error":{"code":"unknown_object","message":"no \"o7\", see /v1/objects"}}}
)");
}

TEST(JsonlWriter, WritesNothingForAFileWithoutAnswers) {
  const std::vector<AnalysisQuery> queries = analysis_testing::WriterQueries();
  std::ostringstream out;
  JsonlWriter writer(out, queries);
  EpisodeAnswers failed;
  failed.file = "library/cut.db";
  failed.outcome = EpisodeAnswers::Outcome::kFailed;
  writer.Write(failed);
  EXPECT_EQ(out.str(), "");
}

}  // namespace
}  // namespace simrip
