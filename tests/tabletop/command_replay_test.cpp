// SimRip — the robot's command log and the replay it allows: every command the robot took up
// is in the episode with the tick it took effect in, and `simrip record --replay` re-runs the
// scene, seed and log into the very same episode, however the original's ticks fell on the
// wall clock (a stop posted while a command ran, flat out or in lock-step).
#include <algorithm>
#include <fstream>
#include <future>

#include <gtest/gtest.h>

#include "database/database.hpp"
#include "schema/episode_store.hpp"
#include "tabletop/command_log.hpp"
#include "tabletop/episode_replay.hpp"
#include "tests/tabletop/lock_step_recording.hpp"
#include "tests/temp_folder.hpp"

namespace simrip {
namespace {

using testing::Action;
using testing::Answer;
using testing::LockStepRecording;
using testing::Rows;
using testing::TargetAt;
using testing::Wait;

std::vector<CommandRow> LogOf(const std::filesystem::path& path) {
  auto reader = EpisodeReader::Open(path);
  EXPECT_TRUE(reader.has_value());
  return reader ? (*reader)->Commands() : std::vector<CommandRow>{};
}

//! A look, a put with nothing held (refused by the robot), a long wait halted by a stop
//! posted on the wall clock's say-so, and a touch; the recording then stops.
void DriveTheRobot(LockStepRecording& recording, bool lock_step) {
  if (lock_step) {
    recording.AwaitIdle();
  } else {
    recording.AwaitTick(1500);  // past the scene's script, whose procedures would refuse ours
  }
  RobotCommands& robot = recording.robot();
  RobotCommand look = Action(CommandAction::kLookAt);
  look.point = Vec3{-0.12, 0.08, 0.0};
  ASSERT_TRUE(robot.Run(look).has_value());
  RobotCommand put = Action(CommandAction::kPut);
  put.point = Vec3{-0.2, 0.1, 0.0};
  ASSERT_FALSE(robot.Run(put).has_value());
  auto waiting = std::async(std::launch::async, [&robot] { return robot.Run(Wait(300.0)); });
  while (!robot.InHand() || robot.Pending()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(robot.Run(Action(CommandAction::kStop)).has_value());
  EXPECT_FALSE(waiting.get()->succeeded);
  RobotCommand touch = Action(CommandAction::kTouch);
  touch.object = TargetAt(1, {-0.15, 0.05, 0.025}, {0.05, 0.05, 0.05});
  touch.manner = Manner::kFast;
  ASSERT_TRUE(robot.Run(touch).has_value());
  recording.Stop();
}

class CommandReplayTest : public ::testing::TestWithParam<bool> {};

TEST_P(CommandReplayTest, TheLogHoldsEveryCommandWithItsTickAndItsReplayIsTheSameEpisode) {
  testing::TempFolder folder("replay");
  const auto original = folder.path() / "original.db";
  {
    LockStepRecording recording(original, GetParam());
    DriveTheRobot(recording, GetParam());
  }
  // The scene's own robot actions (grounding's waits and looks) came first, by the same path.
  std::vector<CommandRow> log;
  int scripted = 0;
  for (const CommandRow& row : LogOf(original)) {
    if (ScriptedInJson(row.command)) {
      EXPECT_EQ(log.size(), 0u) << "a scene action after a client's command";
      ++scripted;
    } else {
      log.push_back(row);
    }
  }
  EXPECT_EQ(scripted, 5);
  ASSERT_EQ(log.size(), 5u);
  const std::vector<std::string> actions = {log[0].action, log[1].action, log[2].action, log[3].action, log[4].action};
  EXPECT_EQ(actions, (std::vector<std::string>{"look_at", "put", "wait", "stop", "touch"}));
  for (std::size_t i = 0; i < log.size(); ++i) {
    EXPECT_EQ(log[i].seq, static_cast<std::int64_t>(scripted + i + 1));
    ASSERT_TRUE(log[i].end_tick.has_value()) << log[i].action;
    EXPECT_GE(*log[i].end_tick, log[i].tick);
    if (i > 0) {
      EXPECT_GE(log[i].tick, log[i - 1].tick);
    }
  }
  EXPECT_NE(log[1].outcome.find("not_holding"), std::string::npos) << log[1].outcome;
  EXPECT_EQ(log[1].end_tick, log[1].tick) << "refused where it was taken up";
  EXPECT_NE(log[2].outcome.find("stopped"), std::string::npos) << log[2].outcome;
  EXPECT_EQ(*log[2].end_tick, log[3].tick) << "the wait ends in the tick the stop halted it in";
  EXPECT_LT(log[3].tick - log[2].tick, 30000) << "halted long before its 300 s";

  const auto plan = ReplayPlanFor(original);
  ASSERT_TRUE(plan.has_value()) << plan.error();
  ASSERT_TRUE(plan->replay.has_value());
  EXPECT_EQ(plan->replay->size(), 10u);
  const auto replayed = folder.path() / "replayed.db";
  std::atomic<bool> never{false};
  ASSERT_TRUE(RecordScenario(*plan, replayed, never).has_value());
  const std::string rows = Rows(original);
  EXPECT_GT(rows.size(), 10000u);
  EXPECT_TRUE(rows == Rows(replayed)) << "the replay differs from the episode it replays";
}

INSTANTIATE_TEST_SUITE_P(BothModes, CommandReplayTest, ::testing::Values(true, false),
                         [](const auto& info) { return info.param ? "LockStep" : "FlatOut"; });

TEST(CommandReplayTest, ACommandRefusedWhileTheScenesScriptHadTheRobotIsRefusedAgainInTheReplay) {
  testing::TempFolder folder("replay");
  const auto original = folder.path() / "original.db";
  {
    LockStepRecording recording(original, false);
    recording.AwaitTick(200);  // grounding's robot is in its script's first look
    RobotCommand look = Action(CommandAction::kLookAt);
    look.point = Vec3{-0.12, 0.08, 0.0};
    const Answer refused = recording.robot().Run(look);
    ASSERT_FALSE(refused.has_value());
    EXPECT_EQ(refused.error().code, "robot_busy");
    recording.AwaitTick(1500);
    recording.Stop();
  }
  const std::vector<CommandRow> log = LogOf(original);
  ASSERT_TRUE(std::any_of(log.begin(), log.end(), [](const CommandRow& row) {
    return !ScriptedInJson(row.command) && row.outcome.find("robot_busy") != std::string::npos;
  })) << "the refusal is logged";
  const auto plan = ReplayPlanFor(original);
  ASSERT_TRUE(plan.has_value()) << plan.error();
  const auto replayed = folder.path() / "replayed.db";
  std::atomic<bool> never{false};
  ASSERT_TRUE(RecordScenario(*plan, replayed, never).has_value());
  EXPECT_TRUE(Rows(original) == Rows(replayed)) << "the replay ran what the original refused";
}

TEST(CommandLogTest, CommandsReadBackExactlyAndADamagedLogNamesItsRow) {
  RobotCommand put = Action(CommandAction::kPut);
  put.placement = Placement::kNextTo;
  put.reference = TargetAt(4, {0.1 / 3.0, -0.2, 0.0225}, {0.045, 0.045, 0.045});
  put.object = TargetAt(2, {1e-17, 0.3, 0.03}, {0.06, 0.06, 0.06});
  put.manner = Manner::kSlow;
  put.nearby = {TargetAt(5, {-0.2, 0.1, 0.02}, {0.04, 0.04, 0.04}), TargetAt(9, {-0.25, 1.0 / 7.0, 0.03}, {0.06, 0.05, 0.06})};
  const auto back = CommandFromJson(CommandToJson(put));
  ASSERT_TRUE(back.has_value()) << back.error();
  EXPECT_TRUE(*back == put) << CommandToJson(*back);
  // Every placement, with a second reference, a ball and a viewer.
  put.second_reference = TargetAt(6, {0.05, 0.05, 0.02}, {0.04, 0.04, 0.04});
  put.second_reference->round = true;
  put.viewer = Viewer{{0.8, -1.0 / 3.0, 0.5}, true};
  for (std::size_t i = 0; i < kPlacementNames.size(); ++i) {
    put.placement = static_cast<Placement>(i);
    const auto each = CommandFromJson(CommandToJson(put));
    ASSERT_TRUE(each.has_value()) << each.error();
    EXPECT_TRUE(*each == put) << CommandToJson(*each);
  }
  // A log written before balls were marked and placements took sides reads as it did.
  const auto older = CommandFromJson(
      R"({"action":"put","manner":"normal","placement":"next_to","height":0.1,"seconds":0,)"
      R"("reference":{"id":4,"centre":[0,0,0.02],"size":[0.04,0.04,0.04]}})");
  ASSERT_TRUE(older.has_value()) << older.error();
  EXPECT_FALSE(older->reference->round);
  EXPECT_FALSE(older->viewer.has_value());
  EXPECT_FALSE(CommandFromJson(R"({"action":"put","manner":"normal","placement":"under","height":0.1,"seconds":0})"));

  EXPECT_FALSE(CommandFromJson("[1, 2]").has_value());
  EXPECT_FALSE(CommandFromJson(R"({"action":"dance","manner":"normal"})").has_value());
  const std::vector<CommandRow> damaged = {{1, 10, "put", CommandToJson(put), 20, "{}"},
                                           {2, 30, "touch", R"({"action":"touch"})", std::nullopt, ""}};
  const auto schedule = ScheduleFromLog(damaged);
  ASSERT_FALSE(schedule.has_value());
  EXPECT_NE(schedule.error().find("command 2 (tick 30)"), std::string::npos) << schedule.error();
  const std::vector<CommandRow> backwards = {{1, 30, "put", CommandToJson(put), 40, "{}"},
                                             {2, 10, "put", CommandToJson(put), 20, "{}"}};
  ASSERT_FALSE(ScheduleFromLog(backwards).has_value());
  EXPECT_NE(ScheduleFromLog(backwards).error().find("out of tick order"), std::string::npos);
}

TEST(CommandReplayTest, WhatCannotBeReplayedIsRefusedWithTheReason) {
  testing::TempFolder folder("replay");
  const auto text = folder.path() / "notes.txt";
  std::ofstream(text) << "not an episode";
  EXPECT_FALSE(ReplayPlanFor(text).has_value());
  EXPECT_FALSE(ReplayPlanFor(folder.path() / "missing.db").has_value());

  // An episode whose log a later hand damaged: the replay says which row.
  const auto original = folder.path() / "original.db";
  {
    LockStepRecording recording(original);
    recording.AwaitIdle();
    ASSERT_TRUE(recording.robot().Run(Wait(0.2)).has_value());
    recording.Stop();
  }
  ASSERT_TRUE(ReplayPlanFor(original).has_value());
  {
    Database db(original, SQLITE_OPEN_READWRITE);
    db.Exec("UPDATE commands SET command = '{\"action\":' WHERE seq = 1");
  }
  const auto damaged = ReplayPlanFor(original);
  ASSERT_FALSE(damaged.has_value());
  EXPECT_NE(damaged.error().find("command log is damaged: command 1"), std::string::npos) << damaged.error();
}

}  // namespace
}  // namespace simrip
