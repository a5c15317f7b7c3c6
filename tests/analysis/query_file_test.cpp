// SimRip tests — analysis/query_file: comments and blank lines, line numbers, every error at once.
#include "analysis/query_file.hpp"

#include <sstream>

#include <gtest/gtest.h>

namespace simrip {
namespace {

TEST(QueryFile, SkipsBlankLinesAndCommentsAndKeepsLineNumbers) {
  std::istringstream in("# a comment\n\n{\"query\":\"world\"}\r\n   # indented comment\n  \n{\"query\":\"events\"}\n");
  const auto queries = ReadQueries(in, "q.jsonl");
  ASSERT_TRUE(queries.has_value());
  ASSERT_EQ(queries->size(), 2u);
  EXPECT_EQ((*queries)[0].kind, QueryKind::kWorld);
  EXPECT_EQ((*queries)[0].line, 3);
  EXPECT_EQ((*queries)[1].kind, QueryKind::kEvents);
  EXPECT_EQ((*queries)[1].line, 6);
}

TEST(QueryFile, ReportsEveryBadLineByNumber) {
  std::istringstream in("{\"query\":\"world\"}\n{\"query\":\"nope\"}\n# fine\n{\"query\":\"track\"}\n");
  const auto queries = ReadQueries(in, "q.jsonl");
  ASSERT_FALSE(queries.has_value());
  ASSERT_EQ(queries.error().size(), 2u);
  EXPECT_TRUE(queries.error()[0].starts_with("q.jsonl:2: unknown query \"nope\"")) << queries.error()[0];
  EXPECT_EQ(queries.error()[1], "q.jsonl:4: \"object\" is required for a track query");
}

TEST(QueryFile, RefusesAFileWithoutQueries) {
  std::istringstream in("# nothing here\n\n");
  const auto queries = ReadQueries(in, "q.jsonl");
  ASSERT_FALSE(queries.has_value());
  ASSERT_EQ(queries.error().size(), 1u);
  EXPECT_TRUE(queries.error()[0].starts_with("q.jsonl: no queries")) << queries.error()[0];
}

TEST(QueryFile, NamesAFileThatCannotBeRead) {
  const auto queries = LoadQueries("/nonexistent/queries.jsonl");
  ASSERT_FALSE(queries.has_value());
  EXPECT_EQ(queries.error().front(), "/nonexistent/queries.jsonl: cannot read the query file; check the path");
}

}  // namespace
}  // namespace simrip
