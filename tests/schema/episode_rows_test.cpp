// SimRip — tests for schema/episode_rows.hpp: the micrometre conversions the track relies on.
#include "schema/episode_rows.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace simrip {
namespace {

TEST(EpisodeRowsTest, FromMicroGivesTheDoubleNearestTheDecimal) {
  for (std::int64_t um : {std::int64_t{0}, std::int64_t{1}, std::int64_t{3}, std::int64_t{-7},
                          std::int64_t{123'456}, std::int64_t{-1'500'001},
                          std::int64_t{987'654'321}}) {
    const std::string decimal = std::to_string(um) + "e-6";
    EXPECT_EQ(FromMicro(um), std::strtod(decimal.c_str(), nullptr)) << decimal;
  }
  for (std::int64_t um = -200'000; um <= 200'000; ++um) {
    ASSERT_EQ(ToMicro(FromMicro(um)), um);
  }
}

TEST(EpisodeRowsTest, ToMicroRoundsToTheNearestMicrometre) {
  EXPECT_EQ(ToMicro(0.0000014), 1);
  EXPECT_EQ(ToMicro(0.0000016), 2);
  EXPECT_EQ(ToMicro(-0.0000016), -2);
  EXPECT_EQ(ToMicro(1.25), 1'250'000);
}

}  // namespace
}  // namespace simrip
