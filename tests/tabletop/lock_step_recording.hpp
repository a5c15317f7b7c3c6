// SimRip — a tabletop recording on a thread of its own whose robot a test drives as a client
// would, and an episode file's rows as text, for tests that compare two episodes.
#pragma once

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

namespace simrip::testing {

using Answer = std::expected<CommandOutcome, CommandRefusal>;

//! Every row of every table of an episode file as text, the episode's id and start time masked
//! (they name the wall clock).
inline std::string Rows(const std::filesystem::path& path) {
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
inline CommandTarget TargetAt(ObjectId id, Vec3 centre, Vec3 size) { return CommandTarget{id, centre, size}; }

inline RobotCommand Wait(double seconds) {
  RobotCommand command;
  command.action = CommandAction::kWait;
  command.seconds = seconds;
  return command;
}

inline RobotCommand Action(CommandAction action) {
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

}  // namespace simrip::testing
