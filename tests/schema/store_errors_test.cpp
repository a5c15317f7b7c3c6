// SimRip — tests for schema/store_errors.hpp: SQLite result codes to StoreError codes and messages.
#include "schema/store_errors.hpp"

#include <gtest/gtest.h>

namespace simrip {
namespace {

using Code = StoreError::Code;

TEST(StoreErrorsTest, CodesFollowWhatWentWrong) {
  EXPECT_EQ(CodeFor(SQLITE_FULL), Code::kDiskFull);
  EXPECT_EQ(CodeFor(SQLITE_CORRUPT), Code::kCorrupt);
  EXPECT_EQ(CodeFor(SQLITE_CORRUPT_INDEX), Code::kCorrupt);
  EXPECT_EQ(CodeFor(SQLITE_IOERR_SHORT_READ), Code::kCorrupt);  // read past a truncated end
  EXPECT_EQ(CodeFor(SQLITE_NOTADB), Code::kNotAnEpisode);
  EXPECT_EQ(CodeFor(SQLITE_IOERR_WRITE), Code::kIo);
  EXPECT_EQ(CodeFor(SQLITE_IOERR_FSYNC), Code::kIo);
  EXPECT_EQ(CodeFor(SQLITE_CANTOPEN), Code::kIo);
  EXPECT_EQ(CodeFor(SQLITE_READONLY), Code::kIo);
}

TEST(StoreErrorsTest, MessageNamesFileDeedCauseAndRemedy) {
  const StoreError error =
      ToStoreError(SqliteError(SQLITE_FULL, "database or disk is full"), "/d/ep.sqlite", "commit");
  EXPECT_EQ(error.code, Code::kDiskFull);
  EXPECT_EQ(error.message.rfind("/d/ep.sqlite: cannot commit: database or disk is full", 0), 0u)
      << error.message;
  EXPECT_NE(error.message.find("free disk space"), std::string::npos) << error.message;
  EXPECT_EQ(error.message.find('\n'), std::string::npos);
}

}  // namespace
}  // namespace simrip
