#include "query/episode_clock.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace simrip {
namespace {

TEST(EpisodeClockTest, DecimalTimesLandOnTheirTicks) {
  const EpisodeClock clock(std::chrono::milliseconds(10));
  EXPECT_EQ(clock.Resolve(TimeSpec::At(0.07), 1000).value(), 7);
  EXPECT_EQ(clock.Resolve(TimeSpec::At(0.29), 1000).value(), 29);
  EXPECT_EQ(clock.Resolve(TimeSpec::At(0.0), 1000).value(), 0);
  EXPECT_EQ(clock.Resolve(TimeSpec::At(-0.0), 1000).value(), 0);
  EXPECT_EQ(clock.Resolve(TimeSpec::At(0.0149), 1000).value(), 1);
  EXPECT_EQ(clock.Resolve(TimeSpec::Latest(), 1000).value(), 1000);
}

TEST(EpisodeClockTest, TimesOutsideTheEpisodeSayWhy) {
  const EpisodeClock clock(std::chrono::milliseconds(10));
  EXPECT_EQ(clock.Resolve(TimeSpec::At(-0.01), 1000).error().code, QueryError::Code::kBeforeHistory);
  const auto after = clock.Resolve(TimeSpec::At(10.01), 1000);
  EXPECT_EQ(after.error().code, QueryError::Code::kAfterLatest);
  EXPECT_EQ(after.error().message, "the episode ends at t=10.00; use t<=10.00 or t=latest");
  EXPECT_EQ(clock.Resolve(TimeSpec::At(10.009), 1000).value(), 1000);
  EXPECT_EQ(clock.Resolve(TimeSpec::At(std::numeric_limits<double>::max()), 1000).error().code,
            QueryError::Code::kAfterLatest);
  EXPECT_EQ(clock.Resolve(TimeSpec::At(std::nan("")), 1000).error().code, QueryError::Code::kBadRequest);
  EXPECT_EQ(clock.Resolve(TimeSpec::At(INFINITY), 1000).error().code, QueryError::Code::kBadRequest);
}

TEST(EpisodeClockTest, TickTimesAreTheDoublesNearestTheirDecimals) {
  const EpisodeClock clock(std::chrono::milliseconds(10));
  EXPECT_EQ(clock.SecondsOf(70), 0.7);
  EXPECT_EQ(clock.SecondsOf(29), 0.29);
  EXPECT_EQ(clock.SecondsOf(360000), 3600.0);
}

TEST(EpisodeClockTest, AnEpisodeWithNoCommittedTickAnswersNoTime) {
  const EpisodeClock clock(std::chrono::milliseconds(10));
  EXPECT_EQ(clock.Resolve(TimeSpec::Latest(), -1).error().code, QueryError::Code::kAfterLatest);
  EXPECT_EQ(clock.Resolve(TimeSpec::At(0.0), -1).error().code, QueryError::Code::kAfterLatest);
}

TEST(EpisodeClockTest, StepsRoundToWholeTicksOfAtLeastOne) {
  const EpisodeClock clock(std::chrono::milliseconds(10));
  EXPECT_EQ(clock.StepTicks(0.1), 10);
  EXPECT_EQ(clock.StepTicks(0.0001), 1);
  EXPECT_EQ(clock.StepTicks(0.026), 3);
  // Saturates instead of leaving the tick range (llround of 1e300 is undefined).
  EXPECT_EQ(clock.StepTicks(1e300), 1'000'000'000'000'000);
}

}  // namespace
}  // namespace simrip
