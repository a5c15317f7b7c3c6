#include "recorder/recorder.hpp"

#include <gtest/gtest.h>

#include "tests/recorded_episode.hpp"

namespace simrip {
namespace {

class RecorderTest : public ::testing::Test {
 protected:
  testing::TempEpisodePath path_{"recorder"};
};

TEST_F(RecorderTest, KeyframesFallOnTheirPeriodStartingAtTickZero) {
  testing::RecordScenarioWithLiveStates(path_.path(), "bounce", 1, 240);
  auto reader = EpisodeReader::Open(path_.path()).value();
  EXPECT_EQ(reader->KeyframeAtOrBefore(0)->first, 0);
  EXPECT_EQ(reader->KeyframeAtOrBefore(49)->first, 0);
  EXPECT_EQ(reader->KeyframeAtOrBefore(77)->first, 50);
  EXPECT_EQ(reader->KeyframeAtOrBefore(240)->first, 200);
  EXPECT_EQ(reader->LatestTick(), 240);
  EXPECT_TRUE(reader->Finished());
}

TEST_F(RecorderTest, CommitsComeEveryPeriodAndOnlyThen) {
  RecordingPlan plan;
  auto writer = EpisodeWriter::Create(path_.path(), MetaFor(plan)).value();
  Recorder recorder(plan.model, *writer, RecorderOptions{});
  auto script = MakeScriptedScenario("bounce", 1, plan.model);
  for (Tick tick = 1; tick <= 250; ++tick) ASSERT_TRUE(recorder.Step(script->InputFor(tick)));
  auto reader = EpisodeReader::Open(path_.path()).value();
  EXPECT_EQ(reader->LatestTick(), 200);
  EXPECT_EQ(recorder.committed_tick(), 200);
  EXPECT_EQ(reader->Inputs(1, 250).size(), 200u);  // the rest is not yet durable
  EXPECT_FALSE(reader->Finished());
}

TEST_F(RecorderTest, TrackRowsAreTheLiveStateRoundedOnTheGrid) {
  const auto live = testing::RecordScenarioWithLiveStates(path_.path(), "bounce", 2, 300);
  auto reader = EpisodeReader::Open(path_.path()).value();
  for (Tick tick = 10; tick <= 300; tick += 10) {
    const WorldState state = DecodeState(live.states[tick]).value();
    for (const ObjectState& object : state.objects) {
      TrackRow expected = TrackRowOf(object, tick);
      TrackRow stored = reader->TrackAtOrBefore(object.id, tick).value();
      EXPECT_LE(stored.tick, tick);
      stored.tick = tick;
      EXPECT_EQ(stored, expected) << FormatObjectId(object.id) << " at " << tick;
    }
  }
}

TEST_F(RecorderTest, ObjectsAtRestCostNoTrackRows) {
  testing::RecordScenarioWithLiveStates(path_.path(), "bounce", 2, 1500);
  auto reader = EpisodeReader::Open(path_.path()).value();
  std::size_t moving_rows = 0, resting_rows = 0;
  for (const ObjectRow& object : reader->Objects()) {
    moving_rows += reader->Track(object.id, 10, 80).size();
    resting_rows += reader->Track(object.id, 1000, 1500).size();
  }
  EXPECT_EQ(moving_rows, 6u * 8u);   // every grid tick while the balls roll (one stops by 0.95 s)
  EXPECT_EQ(resting_rows, 0u);       // the balls are at rest by then
}

TEST_F(RecorderTest, ObjectsAndEventsAreStoredAsTheyHappen) {
  testing::RecordScenarioWithLiveStates(path_.path(), "leave_return", 1, 700);
  auto reader = EpisodeReader::Open(path_.path()).value();
  const auto objects = reader->Objects();
  ASSERT_EQ(objects.size(), 3u);
  EXPECT_EQ(objects[2].properties.shape, Shape::kBlock);
  EXPECT_EQ(objects[0].first_tick, 1);
  const auto left = reader->Events(0, 700, EventType::kLeftView);
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left[0].tick, 150);
  EXPECT_EQ(reader->Events(0, 700, std::nullopt, ObjectId{3}).front().type, EventType::kAppeared);
}

}  // namespace
}  // namespace simrip
