// SimRip — tests for schema/input_chunk.hpp: the byte layout of input_chunks.records.
#include "schema/input_chunk.hpp"

#include <gtest/gtest.h>

#include "episode_fixtures.hpp"

namespace simrip {
namespace {

using Records = std::vector<std::uint8_t>;

TEST(InputChunkTest, LengthPrefixIsUnsignedLeb128) {
  Records records;
  AppendRecord(records, Bytes{});
  AppendRecord(records, Bytes(127, 0xaa));
  AppendRecord(records, Bytes(128, 0xbb));
  AppendRecord(records, Bytes(300, 0xcc));
  ASSERT_EQ(records.size(), 1 + (1 + 127) + (2 + 128) + (2 + 300));
  EXPECT_EQ(records[0], 0x00);
  EXPECT_EQ(records[1], 0x7f);
  EXPECT_EQ(records[1 + 1 + 127], 0x80);      // 128 = 0b1'0000000: low group with the
  EXPECT_EQ(records[1 + 1 + 127 + 1], 0x01);  // continuation bit, then 1
  const std::size_t fourth = 1 + 128 + 130;
  EXPECT_EQ(records[fourth], 0xac);  // 300 = 0b10'0101100
  EXPECT_EQ(records[fourth + 1], 0x02);
}

TEST(InputChunkTest, SplitGivesBackEveryRecordInOrder) {
  Records records;
  std::vector<Bytes> inputs;
  for (Tick tick = 1; tick <= kInputChunkTicks; ++tick) {
    inputs.push_back(testing::SampleInput(tick));
    AppendRecord(records, inputs.back());
  }
  const auto split = SplitRecords(records, kInputChunkTicks);
  ASSERT_TRUE(split.has_value());
  ASSERT_EQ(split->size(), inputs.size());
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    EXPECT_EQ(Bytes((*split)[i].begin(), (*split)[i].end()), inputs[i]) << "record " << i;
  }
}

TEST(InputChunkTest, SplitRejectsWhatDoesNotParseExactly) {
  Records records;
  AppendRecord(records, Bytes(5, 1));
  AppendRecord(records, Bytes(200, 2));
  EXPECT_TRUE(SplitRecords(records, 2).has_value());
  EXPECT_FALSE(SplitRecords(records, 1).has_value());  // more records than the row says
  EXPECT_FALSE(SplitRecords(records, 3).has_value());  // fewer
  Records cut(records.begin(), records.end() - 1);
  EXPECT_FALSE(SplitRecords(cut, 2).has_value());  // payload cut short
  Records cut_in_prefix(records.begin(), records.begin() + 7);
  EXPECT_FALSE(SplitRecords(cut_in_prefix, 2).has_value());  // ends inside a length prefix
  Records trailing = records;
  trailing.push_back(0x05);
  EXPECT_FALSE(SplitRecords(trailing, 2).has_value());  // a third, truncated record
  Records endless(11, 0xff);
  EXPECT_FALSE(SplitRecords(endless, 1).has_value());  // a length longer than 64 bits
  EXPECT_FALSE(SplitRecords(records, -1).has_value());
}

}  // namespace
}  // namespace simrip
