// SimRip — lock-step recording (RecordingPlan::lock_step): time passes only while the scene's
// script plays or a client's command runs, so the same scene, seed and commands give the same
// episode on an idle machine and beside a CPU hog; a wait lets time pass; a stop halts the
// command in hand in either mode.
#include <sqlite3.h>

#include <atomic>
#include <chrono>
#include <future>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "tabletop/robot_commands.hpp"
#include "tabletop/scenario_recording.hpp"
#include "tabletop/scenario_registry.hpp"
#include "tests/temp_folder.hpp"

namespace simrip {
namespace {

using Answer = std::expected<CommandOutcome, CommandRefusal>;

//! Every row of every table of an episode file as text, the episode's id and start time masked
//! (they name the wall clock).
std::string Rows(const std::filesystem::path& path) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  std::vector<std::string> tables;
  const auto collect = [](void* out, int, char** values, char**) {
    static_cast<std::vector<std::string>*>(out)->push_back(values[0]);
    return 0;
  };
  sqlite3_exec(db, "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name", collect, &tables, nullptr);
  std::string rows;
  for (const std::string& table : tables) {
    sqlite3_stmt* statement = nullptr;
    sqlite3_prepare_v2(db, ("SELECT * FROM " + table).c_str(), -1, &statement, nullptr);
    while (sqlite3_step(statement) == SQLITE_ROW) {
      rows += table;
      for (int i = 0; i < sqlite3_column_count(statement); ++i) {
        const std::string column = sqlite3_column_name(statement, i);
        const bool masked = table == "episode" && (column == "episode_id" || column == "started_at");
        const auto* bytes = static_cast<const char*>(sqlite3_column_blob(statement, i));
        rows += '|';
        if (!masked && bytes != nullptr) rows.append(bytes, static_cast<std::size_t>(sqlite3_column_bytes(statement, i)));
      }
      rows += "\n";
    }
    sqlite3_finalize(statement);
  }
  sqlite3_close(db);
  return rows;
}

//! A point on the table, as a command aims at it.
CommandTarget TargetAt(ObjectId id, Vec3 centre, Vec3 size) { return CommandTarget{id, centre, size}; }

RobotCommand Wait(double seconds) {
  RobotCommand command;
  command.action = CommandAction::kWait;
  command.seconds = seconds;
  return command;
}

RobotCommand Action(CommandAction action) {
  RobotCommand command;
  command.action = action;
  return command;
}

//! `grounding` recorded in lock-step into `path` on a thread; `client` posts commands to the
//! robot once the scene's script has played out, then the recording stops, idle.
class LockStepRecording {
 public:
  LockStepRecording(const std::filesystem::path& path, bool lock_step = true) : robot_(lock_step) {
    plan_.scenario = "grounding";
    plan_.seed = 2;
    plan_.lock_step = lock_step;
    plan_.commands = &robot_;
    if (!lock_step) plan_.ticks = 6000;  // flat out, not paced: a bound, never reached
    recording_ = std::async(std::launch::async, [this, path] {
      return RecordScenario(plan_, path, stop_, [this](Tick tick) { committed_ = tick; });
    });
  }
  ~LockStepRecording() { Stop(); }

  RobotCommands& robot() { return robot_; }
  Tick committed() const { return committed_.load(); }

  //! Waits (on the wall clock, bounded) until the recording has passed `tick`.
  void AwaitTick(Tick tick) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (committed_.load() < tick && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_GE(committed_.load(), tick);
  }

  //! Waits (on the wall clock, bounded) until the recording has no work left and is waiting.
  void AwaitIdle() {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (!robot_.Idle() && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_TRUE(robot_.Idle()) << "the recording never went idle";
  }

  Tick Stop() {
    stop_ = true;
    if (!recording_.valid()) return -1;
    const auto done = recording_.get();
    EXPECT_TRUE(done.has_value());
    return done.value_or(-1);
  }

 private:
  RobotCommands robot_;
  RecordingPlan plan_;
  std::atomic<bool> stop_{false};
  std::atomic<Tick> committed_{0};
  std::future<std::expected<Tick, StoreError>> recording_;
};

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
    recording.AwaitTick(1100);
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
