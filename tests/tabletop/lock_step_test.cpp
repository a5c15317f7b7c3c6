// SimRip — lock-step recording (RecordingPlan::lock_step): time passes only while the scene's
// script plays or a client's command runs, so the same scene, seed and commands give the same
// episode on an idle machine and beside a CPU hog; a wait lets time pass; a stop halts the
// command in hand in either mode.
#include <atomic>
#include <chrono>
#include <future>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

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

//! Runs the same commands on a fresh recording; `hog` threads spin on the other cores meanwhile.
std::string RunCommands(const std::filesystem::path& path, int hogs) {
  std::atomic<bool> hogging{true};
  std::vector<std::thread> hog_threads;
  for (int i = 0; i < hogs; ++i) {
    hog_threads.emplace_back([&hogging] {
      volatile double x = 1.0;
      while (hogging.load()) x = x * 1.0000001 + 1e-9;
    });
  }
  {
    LockStepRecording recording(path);
    recording.AwaitIdle();
    RobotCommands& robot = recording.robot();
    RobotCommand look = Action(CommandAction::kLookAt);
    look.point = Vec3{-0.1, 0.1, 0.0};
    RobotCommand touch = Action(CommandAction::kTouch);
    touch.object = TargetAt(1, {-0.15, 0.05, 0.025}, {0.05, 0.05, 0.05});
    touch.manner = Manner::kFast;
    RobotCommand point = Action(CommandAction::kPointAt);
    point.point = Vec3{-0.2, -0.2, 0.0};
    for (const RobotCommand& command : {look, Wait(0.37), touch, point, Wait(1.0)}) {
      const Answer answer = robot.Run(command);
      EXPECT_TRUE(answer.has_value()) << ActionName(command.action) << ": " << answer.error().message;
    }
    recording.Stop();
  }
  hogging = false;
  for (std::thread& hog : hog_threads) hog.join();
  return Rows(path);
}

TEST(LockStepTest, TheSameCommandsGiveTheSameEpisodeOnAnIdleMachineAndBesideACpuHog) {
  testing::TempFolder folder("lock-step");
  const std::string idle = RunCommands(folder.path() / "idle.db", 0);
  const std::string loaded = RunCommands(folder.path() / "loaded.db", 3);
  EXPECT_GT(idle.size(), 10000u);
  EXPECT_TRUE(idle == loaded) << "the episodes differ: " << idle.size() << " and " << loaded.size() << " bytes of rows";
}

TEST(LockStepTest, TimeStandsStillWhileIdleAndAWaitLetsExactlyItsTimePass) {
  testing::TempFolder folder("lock-step");
  LockStepRecording recording(folder.path() / "wait.db");
  recording.AwaitIdle();
  const Tick idle = recording.committed();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(recording.committed(), idle) << "time passed with nothing to do";
  const Answer waited = recording.robot().Run(Wait(1.5));
  ASSERT_TRUE(waited.has_value());
  EXPECT_TRUE(waited->succeeded);
  EXPECT_NEAR(waited->t_end - waited->t_start, 1.5, 0.011);
  // Picked up on the tick after the idle one, answered on the tick it ended, then still again.
  EXPECT_NEAR(waited->t_start, static_cast<double>(idle) * 0.01, 1e-9);
  EXPECT_EQ(waited->tick, idle + 151);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(recording.committed(), waited->tick);
  EXPECT_EQ(recording.Stop(), waited->tick);
}

//! Waits until the plant's side has taken the command of `answer` up, or it was answered.
void AwaitTakenUp(const RobotCommands& robot, std::future<Answer>& answer) {
  while ((!robot.InHand() || robot.Pending()) &&
         answer.wait_for(std::chrono::milliseconds(5)) != std::future_status::ready) {
  }
  ASSERT_NE(answer.wait_for(std::chrono::seconds(0)), std::future_status::ready) << "answered before it was stopped";
}

class StopTest : public ::testing::TestWithParam<bool> {};

TEST_P(StopTest, AStopHaltsTheCommandInHandWhereItIsAndAnswersAtOnce) {
  testing::TempFolder folder("stop");
  LockStepRecording recording(folder.path() / "stop.db", GetParam());
  // Past the scene's script, whose own procedures would refuse a client's command.
  if (GetParam()) {
    recording.AwaitIdle();
  } else {
    recording.AwaitTick(1500);
  }
  RobotCommands& robot = recording.robot();
  auto waiting = std::async(std::launch::async, [&robot] { return robot.Run(Wait(500.0)); });
  AwaitTakenUp(robot, waiting);
  const Answer stopped = robot.Run(Action(CommandAction::kStop));
  ASSERT_TRUE(stopped.has_value()) << stopped.error().message;
  EXPECT_TRUE(stopped->succeeded);
  const Answer halted = waiting.get();
  ASSERT_TRUE(halted.has_value()) << halted.error().message;
  EXPECT_FALSE(halted->succeeded);
  EXPECT_NE(halted->reason.find("stopped"), std::string::npos) << halted->reason;
  EXPECT_LT(halted->t_end, halted->t_start + 500.0);
  EXPECT_GE(halted->tick, stopped->tick);
  // The robot takes commands again at once.
  const Answer next = robot.Run(Wait(0.1));
  ASSERT_TRUE(next.has_value());
  EXPECT_TRUE(next->succeeded);
}

INSTANTIATE_TEST_SUITE_P(BothModes, StopTest, ::testing::Values(true, false),
                         [](const auto& info) { return info.param ? "LockStep" : "FlatOut"; });

TEST(LockStepTest, AStopWithNothingToStopSucceedsAndASecondCommandIsStillRefusedWhileOneRuns) {
  testing::TempFolder folder("stop");
  LockStepRecording recording(folder.path() / "nothing.db");
  recording.AwaitIdle();
  RobotCommands& robot = recording.robot();
  const Answer stopped = robot.Run(Action(CommandAction::kStop));
  ASSERT_TRUE(stopped.has_value());
  EXPECT_TRUE(stopped->succeeded);
  auto waiting = std::async(std::launch::async, [&robot] { return robot.Run(Wait(200.0)); });
  AwaitTakenUp(robot, waiting);
  const Answer refused = robot.Run(Wait(1.0));
  ASSERT_FALSE(refused.has_value());
  EXPECT_EQ(refused.error().code, "robot_busy");
  ASSERT_TRUE(robot.Run(Action(CommandAction::kStop)).has_value());
  EXPECT_FALSE(waiting.get()->succeeded);
}

}  // namespace
}  // namespace simrip
