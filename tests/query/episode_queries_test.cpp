#include "query/episode_queries.hpp"

#include <thread>

#include <gtest/gtest.h>

#include "query/object_views.hpp"
#include "tests/recorded_episode.hpp"
#include "scripted/scenario_parts.hpp"

namespace simrip {
namespace {

using Code = QueryError::Code;

// o1 is on the table from tick 1 and pushed at tick 30; o2 appears only at tick 120.
TickInput LateArrival(Tick tick, const World&) {
  TickInput input;
  if (tick == 1) input.observations.push_back(AppearBall(PaletteColor(0), 0.03, 0.1, 0.0, 0.0));
  if (tick == 30) input.observations.push_back(SeenMoving(1, {0.3, 0.1, 0.0}));
  if (tick == 120) input.observations.push_back(AppearBlock(PaletteColor(2), 0.05, 0.2, 0.2, 0.3));
  return input;
}

class EpisodeQueriesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    live_ = testing::RecordWithLiveStates(path_.path(), 400, LateArrival);
    queries_ = std::move(EpisodeQueries::Open(path_.path()).value());
  }
  ObjectView LiveView(ObjectId id, Tick tick) const {
    return ViewOf(*DecodeState(live_.states[tick]).value().Find(id), EpisodeClock(WorldModel{}.dt));
  }

  testing::TempEpisodePath path_{"queries"};
  testing::LiveEpisode live_;
  std::unique_ptr<EpisodeQueries> queries_;
};

void ExpectSameView(const ObjectView& a, const ObjectView& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.last_seen, b.last_seen);
  EXPECT_EQ(a.properties, b.properties);
}

TEST_F(EpisodeQueriesTest, TheEpisodeDescribesItself) {
  const EpisodeInfo info = queries_->Episode().value();
  EXPECT_EQ(info.latest_tick, 400);
  EXPECT_DOUBLE_EQ(info.t_latest, 4.0);
  EXPECT_EQ(info.object_count, 2u);
  EXPECT_FALSE(info.recording);
  EXPECT_GT(info.size_bytes, 0);
  const EpisodeStatus status = queries_->Status().value();
  EXPECT_EQ(status.id, info.id);
  EXPECT_EQ(status.latest_tick, 400);
  EXPECT_FALSE(status.recording);
  queries_->SetRecording(true);
  EXPECT_TRUE(queries_->Episode().value().recording);
  EXPECT_TRUE(queries_->Status().value().recording);
}

TEST_F(EpisodeQueriesTest, WhereWasXAtTMatchesTheLiveWorldOnAndOffTheGrid) {
  for (Tick tick : {1, 7, 10, 29, 30, 31, 50, 55, 99, 100, 250, 399, 400}) {
    const auto answer = queries_->ObjectAt(1, TimeSpec::At(tick * 0.01));
    ASSERT_TRUE(answer.has_value()) << tick << ": " << answer.error().message;
    EXPECT_EQ(answer->tick, tick);
    ExpectSameView(answer->object, LiveView(1, tick));
  }
}

TEST_F(EpisodeQueriesTest, TimesBetweenTicksAnswerWithTheTickAtOrBefore) {
  EXPECT_EQ(queries_->ObjectAt(1, TimeSpec::At(0.07)).value().tick, 7);
  EXPECT_EQ(queries_->ObjectAt(1, TimeSpec::At(0.0799)).value().tick, 7);
  EXPECT_EQ(queries_->ObjectAt(1, TimeSpec::At(4.009)).value().tick, 400);
  EXPECT_EQ(queries_->ObjectAt(1, TimeSpec::Latest()).value().tick, 400);
}

TEST_F(EpisodeQueriesTest, EachReasonForNoAnswerIsDistinct) {
  EXPECT_EQ(queries_->ObjectAt(9, TimeSpec::At(1.0)).error().code, Code::kUnknownObject);
  EXPECT_EQ(queries_->ObjectAt(2, TimeSpec::At(1.0)).error().code, Code::kNotYetSeen);
  EXPECT_TRUE(queries_->ObjectAt(2, TimeSpec::At(1.2)).has_value());
  EXPECT_EQ(queries_->ObjectAt(1, TimeSpec::At(-0.5)).error().code, Code::kBeforeHistory);
  const auto after = queries_->ObjectAt(1, TimeSpec::At(4.01));
  EXPECT_EQ(after.error().code, Code::kAfterLatest);
  EXPECT_NE(after.error().message.find("t=4.00"), std::string::npos) << after.error().message;
  EXPECT_EQ(queries_->ObjectAt(1, TimeSpec::At(1e300)).error().code, Code::kAfterLatest);
  EXPECT_EQ(queries_->ObjectAt(1, TimeSpec::At(std::nan(""))).error().code, Code::kBadRequest);
  EXPECT_EQ(queries_->WorldAt(TimeSpec::At(5.0)).error().code, Code::kAfterLatest);
}

TEST_F(EpisodeQueriesTest, TheWorldAtTHoldsWhatHadAppearedByThen) {
  const WorldView early = queries_->WorldAt(TimeSpec::At(1.0)).value();
  EXPECT_EQ(early.tick, 100);
  ASSERT_EQ(early.objects.size(), 1u);
  const WorldView late = queries_->WorldAt(TimeSpec::At(3.33)).value();
  ASSERT_EQ(late.objects.size(), 2u);
  ExpectSameView(late.objects[1], LiveView(2, 333));
  EXPECT_FALSE(late.robot.has_value());  // this script sent no proprioception
}

TEST_F(EpisodeQueriesTest, TracksAgreeOnAndOffTheGridAndSkipTicksBeforeAppearing) {
  const auto grid = queries_->Track(2, TimeSpec::At(0.0), TimeSpec::At(4.0), 0.1).value();
  ASSERT_EQ(grid.size(), 29u);  // 1.2, 1.3, ... 4.0
  EXPECT_EQ(grid.front().tick, 120);
  const auto fine = queries_->Track(1, TimeSpec::At(0.25), TimeSpec::At(0.75), 0.01).value();
  ASSERT_EQ(fine.size(), 51u);
  for (const TrackSample& sample : fine) EXPECT_EQ(sample.position, LiveView(1, sample.tick).position);
  const auto coarse = queries_->Track(1, TimeSpec::At(0.3), TimeSpec::At(0.7), 0.1).value();
  for (const TrackSample& sample : coarse) EXPECT_EQ(sample.position, fine[sample.tick - 25].position);
}

TEST_F(EpisodeQueriesTest, TrackRequestsOutOfBoundsAreRefused) {
  EXPECT_EQ(queries_->Track(1, TimeSpec::At(2.0), TimeSpec::At(1.0), 0.1).error().code, Code::kBadRequest);
  EXPECT_EQ(queries_->Track(1, TimeSpec::At(0.0), TimeSpec::At(1.0), 0.0).error().code, Code::kBadRequest);
  EXPECT_EQ(queries_->Track(1, TimeSpec::At(0.0), TimeSpec::At(1.0), -1.0).error().code, Code::kBadRequest);
  EXPECT_EQ(queries_->Track(1, TimeSpec::At(0.0), TimeSpec::At(9.0), 0.1).error().code, Code::kAfterLatest);
  EXPECT_EQ(queries_->Track(7, TimeSpec::At(0.0), TimeSpec::At(1.0), 0.1).error().code, Code::kUnknownObject);
}

TEST_F(EpisodeQueriesTest, ConcurrentQueriesGiveTheSameAnswers) {
  auto ask = [&](std::vector<Vec3>& out) {
    for (int i = 0; i < 200; ++i) {
      out.push_back(queries_->ObjectAt(1, TimeSpec::At(0.013 * i + 0.01)).value().object.position);
    }
  };
  std::vector<Vec3> a, b;
  std::thread first([&] { ask(a); });
  std::thread second([&] { ask(b); });
  first.join();
  second.join();
  EXPECT_EQ(a, b);
  EXPECT_EQ(a[100], LiveView(1, 131).position);
}

TEST(EpisodeQueriesOpenTest, AMissingFileIsReported) {
  const auto opened = EpisodeQueries::Open("no-such-episode.db");
  ASSERT_FALSE(opened.has_value());
  EXPECT_EQ(opened.error().code, StoreError::Code::kNotFound);
}

}  // namespace
}  // namespace simrip
