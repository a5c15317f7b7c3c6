// SimRip — tests of query-string parsing: escapes, repeated names, strict numbers, times.
#include "server/query_string.hpp"

#include <array>
#include <cmath>

#include <gtest/gtest.h>

namespace simrip {
namespace {

TEST(PercentDecodeTest, DecodesEscapesOfEitherCase) {
  EXPECT_EQ(PercentDecode("a%20b"), "a b");
  EXPECT_EQ(PercentDecode("%6f%6F"), "oo");
  EXPECT_EQ(PercentDecode("%25"), "%");
  EXPECT_EQ(PercentDecode(""), "");
  EXPECT_EQ(PercentDecode("%00"), std::string(1, '\0'));
}

TEST(PercentDecodeTest, PlusStaysPlusSoExponentsSurvive) {
  EXPECT_EQ(PercentDecode("1e+5"), "1e+5");
}

TEST(PercentDecodeTest, RejectsMalformedEscapes) {
  for (const char* text : {"%", "%4", "a%", "%zz", "%4g", "%%41", "%-1"}) {
    EXPECT_FALSE(PercentDecode(text)) << text;
  }
}

TEST(QueryParamsTest, ParsesNamesAndValues) {
  const auto params = QueryParams::Parse("t=1.5&from=a%26b&flag");
  ASSERT_TRUE(params);
  EXPECT_EQ(*params->Find("t"), "1.5");
  EXPECT_EQ(*params->Find("from"), "a&b");
  EXPECT_EQ(*params->Find("flag"), "");
  EXPECT_EQ(params->Find("to"), nullptr);
}

TEST(QueryParamsTest, ValueMayContainEquals) {
  const auto params = QueryParams::Parse("eye=x=1");
  ASSERT_TRUE(params);
  EXPECT_EQ(*params->Find("eye"), "x=1");
}

TEST(QueryParamsTest, RepeatedNamesAreRefusedEvenWhenEncodedDifferently) {
  for (const char* query : {"t=1&t=2", "t=1&t=1", "t=1&%74=2", "t&t"}) {
    const auto params = QueryParams::Parse(query);
    ASSERT_FALSE(params) << query;
    EXPECT_EQ(params.error().code, QueryError::Code::kBadRequest);
    EXPECT_NE(params.error().message.find("'t'"), std::string::npos);
  }
}

TEST(QueryParamsTest, BadEscapeInNameOrValueIsRefused) {
  EXPECT_FALSE(QueryParams::Parse("t=%G1"));
  EXPECT_FALSE(QueryParams::Parse("%=1"));
}

TEST(QueryParamsTest, FirstUnknownFindsTheTypo) {
  const auto params = QueryParams::Parse("t=1&stpe=2");
  ASSERT_TRUE(params);
  const std::array<std::string_view, 2> allowed = {"t", "step"};
  EXPECT_EQ(params->FirstUnknown(allowed), "stpe");
  const std::array<std::string_view, 2> both = {"t", "stpe"};
  EXPECT_FALSE(params->FirstUnknown(both));
}

TEST(ParseDecimalTest, AcceptsPlainAndScientificDecimals) {
  EXPECT_EQ(ParseDecimal("x", "12.5"), 12.5);
  EXPECT_EQ(ParseDecimal("x", "-3"), -3.0);
  EXPECT_EQ(ParseDecimal("x", "1e-3"), 0.001);
  EXPECT_EQ(ParseDecimal("x", "1E3"), 1000.0);
  EXPECT_EQ(ParseDecimal("x", "1e300"), 1e300);
}

TEST(ParseDecimalTest, RejectsEverythingElseNamingParameterAndValue) {
  for (const char* text : {"", "abc", "nan", "inf", "0x10", "1.5junk", " 1", "1 ", "+1", "1e400",
                           "-1e400", "1e", "e5", ".", "-"}) {
    const auto parsed = ParseDecimal("step", text);
    ASSERT_FALSE(parsed) << text;
    EXPECT_EQ(parsed.error().code, QueryError::Code::kBadRequest);
    const std::string expected = *text ? std::string("step=") + text : "step is empty";
    EXPECT_NE(parsed.error().message.find(expected), std::string::npos) << parsed.error().message;
  }
}

TEST(ParseDecimalTest, LongBadValuesAreShortenedInTheMessage) {
  const std::string junk(5000, 'z');
  const auto parsed = ParseDecimal("t", junk);
  ASSERT_FALSE(parsed);
  EXPECT_LT(parsed.error().message.size(), 200u);
  EXPECT_NE(parsed.error().message.find("..."), std::string::npos);
}

TEST(ParseTimeTest, AbsentAndLatestMeanLatest) {
  const auto none = QueryParams::Parse("");
  ASSERT_TRUE(none);
  EXPECT_TRUE(ParseTime(*none, "t")->latest);
  const auto latest = QueryParams::Parse("t=latest");
  EXPECT_TRUE(ParseTime(*latest, "t")->latest);
}

TEST(ParseTimeTest, NumbersPassThroughUnclamped) {
  const auto params = QueryParams::Parse("a=-2.5&b=1e300");
  const auto a = ParseTime(*params, "a");
  ASSERT_TRUE(a);
  EXPECT_FALSE(a->latest);
  EXPECT_EQ(a->seconds, -2.5);
  EXPECT_EQ(ParseTime(*params, "b")->seconds, 1e300);
}

TEST(ParseTimeTest, ErrorsSuggestLatest) {
  const auto params = QueryParams::Parse("from=soon");
  const auto from = ParseTime(*params, "from");
  ASSERT_FALSE(from);
  EXPECT_NE(from.error().message.find("from=soon"), std::string::npos);
  EXPECT_NE(from.error().message.find("from=latest"), std::string::npos);
}

}  // namespace
}  // namespace simrip
