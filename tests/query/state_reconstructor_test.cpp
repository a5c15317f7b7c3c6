#include "query/state_reconstructor.hpp"

#include <random>

#include <gtest/gtest.h>

#include "tests/recorded_episode.hpp"

namespace simrip {
namespace {

class StateReconstructorTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    path_ = new testing::TempEpisodePath("reconstruct");
    live_ = new testing::LiveEpisode(testing::RecordScenarioWithLiveStates(path_->path(), "reference", 4, 3000));
  }
  static void TearDownTestSuite() {
    delete live_;
    delete path_;
  }
  static StateReconstructor Open() {
    return StateReconstructor(std::move(EpisodeReader::Open(path_->path()).value()), WorldModel{});
  }
  static testing::TempEpisodePath* path_;
  static testing::LiveEpisode* live_;
};
testing::TempEpisodePath* StateReconstructorTest::path_ = nullptr;
testing::LiveEpisode* StateReconstructorTest::live_ = nullptr;

TEST_F(StateReconstructorTest, EveryTickOfARangeEqualsTheLiveStateByteForByte) {
  StateReconstructor reconstructor = Open();
  for (Tick tick = 940; tick <= 1160; ++tick) {
    ASSERT_EQ(EncodeState(reconstructor.StateAt(tick)), live_->states[tick]) << "tick " << tick;
  }
}

TEST_F(StateReconstructorTest, HundredsOfRandomTicksAcrossTheEpisodeIncludingTheLast) {
  StateReconstructor reconstructor = Open();
  std::mt19937_64 pick(99);
  std::vector<Tick> ticks = {0, 1, 49, 50, 51, 2999, 3000};
  while (ticks.size() < 400) ticks.push_back(static_cast<Tick>(pick() % 3001));
  for (Tick tick : ticks) {
    ASSERT_EQ(EncodeState(reconstructor.StateAt(tick)), live_->states[tick]) << "tick " << tick;
  }
}

TEST_F(StateReconstructorTest, TheEpisodeHadContactsToGetRight) {
  StateReconstructor reconstructor = Open();
  const auto events = reconstructor.reader().Events(0, 3000, EventType::kCollided);
  EXPECT_GE(events.size(), 3u);
}

}  // namespace
}  // namespace simrip
