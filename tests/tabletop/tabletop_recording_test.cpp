// SimRip — recording a tabletop scenario: the plant and controller run, the mental model hears
// only proprioception, and the truth lands in its own file beside the episode.
#include <gtest/gtest.h>

#include "schema/episode_store.hpp"
#include "tabletop/command_log.hpp"
#include "tabletop/scenario_registry.hpp"
#include "plant/truth_log.hpp"
#include "query/episode_queries.hpp"
#include "tabletop/tabletop_source.hpp"
#include "tests/recorded_episode.hpp"

namespace simrip {
namespace {

class TabletopRecordingTest : public ::testing::Test {
 protected:
  void TearDown() override { std::filesystem::remove(TruthPathFor(path_.path())); }

  std::expected<Tick, StoreError> Record(const std::string& scenario, Tick ticks) {
    RecordingPlan plan;
    plan.scenario = scenario;
    plan.seed = 3;
    plan.ticks = ticks;
    const std::atomic<bool> never{false};
    return RecordScenario(plan, path_.path(), never);
  }

  testing::TempEpisodePath path_{"tabletop"};
};

TEST_F(TabletopRecordingTest, TheSelfImageFollowsTheRealArmThroughProprioceptionAlone) {
  ASSERT_EQ(Record("look_around", 400).value(), 400);
  auto queries = EpisodeQueries::Open(path_.path()).value();
  // The same scenario and seed, run beside it, its robot taking up the episode's logged
  // commands (the scene's looks among them) at their ticks: what the robot sensed each tick.
  auto twin = MakeTabletopScenario("look_around", 3);
  twin->TakeRobotScript();
  RobotCommands robot;
  robot.Replay(ScheduleFromLog(EpisodeReader::Open(path_.path()).value()->Commands()).value());
  const double max_opening = twin->plant().config().arm.gripper.max_opening;
  for (Tick tick = 1; tick <= 400; ++tick) {
    robot.Drain(*twin, tick);
    twin->Step();
    twin->Step();
    robot.TakeFinished();
    if (tick % 50 != 0) continue;
    const WorldView world = queries->WorldAt(TimeSpec::At(tick * 0.01)).value();
    ASSERT_TRUE(world.robot.has_value());
    EXPECT_EQ(world.robot->reading, ReadingOf(twin->sensors(), max_opening)) << "tick " << tick;
    // The self-image's head is where the real head is, to within the sensors' noise.
    const Eigen::Vector3d head(world.robot->head_position[0], world.robot->head_position[1],
                               world.robot->head_position[2]);
    EXPECT_LT((head - PlantTruth(twin->plant()).head_pose().translation()).norm(), 0.005) << "tick " << tick;
  }
  // Objects reach the model only through the head camera: every stored one stands where a
  // true object stands (the twin has run to the same instant).
  const auto objects = queries->WorldAt(TimeSpec::Latest()).value().objects;
  EXPECT_FALSE(objects.empty());
  const PlantTruth truth(twin->plant());
  for (const auto& object : objects) {
    const Eigen::Vector3d p(object.position[0], object.position[1], object.position[2]);
    double nearest = 1e9;
    for (int i = 0; i < truth.object_count(); ++i) nearest = std::min(nearest, (truth.object(i).position - p).norm());
    EXPECT_LT(nearest, 0.01) << FormatObjectId(object.id);
  }
}

TEST_F(TabletopRecordingTest, GroundTruthGoesToItsOwnFileBesideTheEpisode) {
  ASSERT_TRUE(Record("drag", 200).has_value());
  const auto truth = TruthPathFor(path_.path());
  ASSERT_TRUE(std::filesystem::exists(truth));
  auto reader = EpisodeReader::Open(truth);
  EXPECT_FALSE(reader.has_value()) << "the truth file must not pass for an episode";
}

TEST_F(TabletopRecordingTest, AnExistingTruthFileStopsTheRecordingBeforeItStarts) {
  { TruthLog existing(TruthPathFor(path_.path())); }
  const auto recorded = Record("drag", 100);
  ASSERT_FALSE(recorded.has_value());
  EXPECT_EQ(recorded.error().code, StoreError::Code::kExists);
  EXPECT_FALSE(std::filesystem::exists(path_.path()));
}

}  // namespace
}  // namespace simrip
