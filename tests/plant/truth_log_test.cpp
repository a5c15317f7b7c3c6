// SimRip — tests of the ground-truth log written beside an episode.
#include "plant/truth_log.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "robot/dynamics.hpp"
#include "tests/plant/hold_torques.hpp"
#include "tests/recorded_episode.hpp"

namespace simrip {
namespace {

double QueryReal(const std::filesystem::path& path, const char* sql) {
  sqlite3* db = nullptr;
  sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* statement = nullptr;
  sqlite3_prepare_v2(db, sql, -1, &statement, nullptr);
  const double value = sqlite3_step(statement) == SQLITE_ROW ? sqlite3_column_double(statement, 0) : -1.0;
  sqlite3_finalize(statement);
  sqlite3_close(db);
  return value;
}

TEST(TruthLogTest, ThePathSitsBesideTheEpisode) {
  EXPECT_EQ(TruthPathFor("runs/table.db"), std::filesystem::path("runs/table.truth.db"));
}

TEST(TruthLogTest, RecordsTrueObjectsAndTheirPosesAtEpisodeTicks) {
  testing::TempEpisodePath path("truth");
  Plant plant{PlantConfig{}};
  PlantObjectSpec heavy;
  heavy.name = "heavy blue block";
  heavy.mass = 0.2;
  heavy.colour = {"blue", {40, 80, 220}};
  heavy.position = Eigen::Vector3d(0.1, -0.2, 0.025);
  plant.AddObject(heavy);
  {
    TruthLog log(path.path());
    log.WriteObjects(plant);
    log.WriteState(plant, 0);
    for (int i = 0; i < 20; ++i) plant.Step(ActuatorCommand{});
    log.WriteState(plant, 10);
  }
  EXPECT_EQ(QueryReal(path.path(), "SELECT mass FROM truth_objects WHERE name = 'heavy blue block'"), 0.2);
  EXPECT_EQ(QueryReal(path.path(), "SELECT count(*) FROM truth_poses"), 2.0);
  EXPECT_NEAR(QueryReal(path.path(), "SELECT x FROM truth_poses WHERE tick = 10"), 0.1, 1e-3);
  EXPECT_EQ(QueryReal(path.path(), "SELECT count(*) FROM truth_robot"), 2.0);
}

//! The (tick, object, part) rows of truth_contacts, in key order.
std::vector<std::tuple<std::int64_t, int, std::string>> ContactRows(const std::filesystem::path& path) {
  sqlite3* db = nullptr;
  sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* statement = nullptr;
  sqlite3_prepare_v2(db, "SELECT tick, object, part FROM truth_contacts ORDER BY tick, object, part", -1, &statement,
                     nullptr);
  std::vector<std::tuple<std::int64_t, int, std::string>> rows;
  while (sqlite3_step(statement) == SQLITE_ROW) {
    rows.emplace_back(sqlite3_column_int64(statement, 0), sqlite3_column_int(statement, 1),
                      reinterpret_cast<const char*>(sqlite3_column_text(statement, 2)));
  }
  sqlite3_finalize(statement);
  sqlite3_close(db);
  return rows;
}

using testing::HoldTorques;

//! Joint angles that put the grasp point near (0, 0, 0.035), the fingers pointing down.
JointVector FingersDown() {
  JointVector q;
  q << 0.0, 1.16, 0.0, 0.76, 0.0, 1.22, 0.0;
  return q;
}

TEST(TruthLogTest, RecordsEveryTickTheFingersHoldAnObjectAndNothingForAnObjectNobodyTouched) {
  testing::TempEpisodePath path("truth-contacts");
  const JointVector q = FingersDown();
  PlantConfig config;
  config.initial_angles = q;
  Plant plant(config);
  const Eigen::Vector3d grasp = PlantTruth(plant).grasp_point();
  plant.AddObject({"block", PlantShape::kBlock, {0.05, 0.05, 0.05}, 0.1, {"green", {0, 200, 0}}, {grasp.x(), grasp.y(), 0.025}});
  plant.AddObject({"far block", PlantShape::kBlock, {0.04, 0.04, 0.04}, 0.1, {"red", {200, 0, 0}}, {0.2, -0.3, 0.02}});
  constexpr int kTicks = 60;
  {
    TruthLog log(path.path());
    log.WriteObjects(plant);
    log.WriteState(plant, 0);
    ActuatorCommand command;
    for (int tick = 1; tick <= kTicks; ++tick) {
      // The fingers close from tick 5 and open again after tick 45.
      command.gripper_force = tick >= 5 && tick <= 45 ? 8.0 : -3.0;
      for (int step = 0; step < 2; ++step) {
        command.torque = HoldTorques(plant, q);
        plant.Step(command);
      }
      if (tick % 10 == 0) log.WriteState(plant, tick);  // sampled as the recorder does
    }
  }
  const auto rows = ContactRows(path.path());
  // The rows are exactly the plant's spells, each step in its episode tick (two steps a tick):
  // every tick the fingers held the block, between the samples too.
  std::vector<std::tuple<std::int64_t, int, std::string>> expected;
  for (const PlantContact& spell : PlantTruth(plant).contacts()) {
    for (std::int64_t tick = (spell.first_step + 1) / 2; tick <= (spell.last_step + 1) / 2; ++tick) {
      expected.emplace_back(tick, spell.object, std::string(ContactPartName(spell.part)));
    }
  }
  std::sort(expected.begin(), expected.end());
  expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
  EXPECT_EQ(rows, expected);
  ASSERT_FALSE(rows.empty());
  std::set<std::int64_t> held;
  for (const auto& [tick, object, part] : rows) {
    EXPECT_EQ(object, 0) << "tick " << tick << ": the far block has no row";
    EXPECT_EQ(part, "finger") << "tick " << tick;
    held.insert(tick);
  }
  EXPECT_EQ(held.size(), rows.size());
  // Each finger travels 2.5 cm at 0.15 m/s: about 17 ticks after tick 5 they meet the block.
  for (std::int64_t tick = 25; tick <= 45; ++tick) EXPECT_TRUE(held.contains(tick)) << "tick " << tick;
  EXPECT_FALSE(held.contains(1)) << "touched before the fingers closed";
  EXPECT_FALSE(held.contains(kTicks)) << "still touching after the fingers opened";
}

TEST(TruthLogTest, RecordsEveryTickTheRobotTouchesTheUsersHand) {
  testing::TempEpisodePath path("truth-user-contacts");
  const JointVector q = FingersDown();
  PlantConfig config;
  config.initial_angles = q;
  Plant plant(config);
  const Eigen::Vector3d grasp = PlantTruth(plant).grasp_point();
  // The hand sweeps through the fingers and away again, 4 cm above the grasp point.
  const Eigen::Vector3d through = grasp + Eigen::Vector3d(0.0, 0.0, 0.04);
  plant.user().MoveHand(through + Eigen::Vector3d(0.3, 0.0, 0.0), 0.2).MoveHand(through, 0.3).MoveHand(
      through + Eigen::Vector3d(0.3, 0.0, 0.0), 0.3);
  constexpr int kTicks = 150;
  {
    TruthLog log(path.path());
    log.WriteObjects(plant);
    log.WriteState(plant, 0);
    ActuatorCommand command;
    for (int tick = 1; tick <= kTicks; ++tick) {
      for (int step = 0; step < 2; ++step) {
        command.torque = HoldTorques(plant, q);
        plant.Step(command);
      }
      if (tick % 10 == 0) log.WriteState(plant, tick);
    }
  }
  std::set<std::pair<std::int64_t, std::string>> expected;
  for (const UserTouch& touch : PlantTruth(plant).user_touches()) {
    expected.emplace((touch.step + 1) / 2, std::string(ContactPartName(touch.part)));
  }
  ASSERT_FALSE(expected.empty()) << "the hand swept past the robot without touching it";
  sqlite3* db = nullptr;
  sqlite3_open_v2(path.path().c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* statement = nullptr;
  sqlite3_prepare_v2(db, "SELECT tick, part, robot_speed, hand_speed FROM truth_user_contacts ORDER BY tick", -1, &statement,
                     nullptr);
  std::set<std::pair<std::int64_t, std::string>> rows;
  std::vector<std::pair<double, double>> speeds;
  while (sqlite3_step(statement) == SQLITE_ROW) {
    rows.emplace(sqlite3_column_int64(statement, 0), reinterpret_cast<const char*>(sqlite3_column_text(statement, 1)));
    speeds.emplace_back(sqlite3_column_double(statement, 2), sqlite3_column_double(statement, 3));
  }
  sqlite3_finalize(statement);
  sqlite3_close(db);
  EXPECT_EQ(rows, expected);
  EXPECT_EQ(ContactRows(path.path()).size(), 0u) << "no object was touched";
  // Touching only while the hand passed: not before it came, not after it left.
  EXPECT_GT(rows.begin()->first, 20);
  EXPECT_LT(rows.rbegin()->first, kTicks - 5);
  // The hand, at about 1 m/s, ran into a robot holding still: at the first touch it closed the gap.
  EXPECT_GT(speeds.front().second, 0.2);
  EXPECT_LT(speeds.front().first, speeds.front().second);
}

TEST(TruthLogTest, AnExistingFileIsNeverOverwritten) {
  testing::TempEpisodePath path("truth-existing");
  { TruthLog first(path.path()); }
  EXPECT_THROW(TruthLog second(path.path()), std::runtime_error);
}

}  // namespace
}  // namespace simrip
