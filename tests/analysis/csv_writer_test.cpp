// SimRip tests — analysis/csv_writer: the exact text for known answers, quoting, stable columns.
#include "analysis/csv_writer.hpp"

#include "analysis/csv_layout.hpp"

#include <sstream>

#include <gtest/gtest.h>

#include "tests/analysis/writer_fixture.hpp"

namespace simrip {
namespace {

TEST(CsvWriter, WritesTheHeaderThenARowPerElement) {
  const std::vector<AnalysisQuery> queries = analysis_testing::WriterQueries();
  std::ostringstream out;
  CsvWriter writer(out, queries);
  writer.Begin();
  writer.Write(analysis_testing::WriterAnswers());
  EXPECT_EQ(out.str(),
            "episode,file,query,name,status,row,error.code,error.message,"
            "track.id,track.samples.t,track.samples.tick,track.samples.position.0,track.samples.position.1,"
            "track.samples.position.2,track.samples.status,"
            "events.events.t,events.events.tick,events.events.type,events.events.object,events.events.other\n"
            "bounce-s1,library/b.db,0,\"hits, all\",200,0,,,,,,,,,,0.55,55,collided,o1,o6\n"
            "bounce-s1,library/b.db,0,\"hits, all\",200,1,,,,,,,,,,0.62,62,collided,o4,o5\n"
            "bounce-s1,library/b.db,1,,404,,unknown_object,\"no \"\"o7\"\", see /v1/objects\",,,,,,,,,,,,\n");
}

TEST(CsvWriter, QuotesCellsWithCommasQuotesAndLineBreaks) {
  EXPECT_EQ(CsvCell("plain"), "plain");
  EXPECT_EQ(CsvCell("a,b"), "\"a,b\"");
  EXPECT_EQ(CsvCell("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(CsvCell("two\nlines"), "\"two\nlines\"");
}

TEST(CsvWriter, ColumnsDependOnTheQueriesOnly) {
  const std::vector<AnalysisQuery> queries = analysis_testing::Queries(R"({"query":"world"})");
  std::ostringstream out;
  CsvWriter writer(out, queries);
  ASSERT_EQ(writer.columns().size(), 8u + KindColumns(QueryKind::kWorld).size());
  EXPECT_EQ(writer.columns()[8], "world.t");
  EXPECT_EQ(writer.columns().back(), "world.objects.weight.category");
}

}  // namespace
}  // namespace simrip
