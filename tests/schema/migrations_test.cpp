// SimRip — tests for schema/migrations.hpp and the SQL under schema/sql/: versions, tables, views.
#include "schema/migrations.hpp"

#include <gtest/gtest.h>

#include <set>

#include "episode_fixtures.hpp"
#include "database/statement.hpp"

namespace simrip {
namespace {

Database Memory() { return Database(":memory:", SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE); }

std::set<std::string> SchemaNames(Database& db, const char* type) {
  std::set<std::string> names;
  Statement select(db, "SELECT name FROM sqlite_schema WHERE type = ?1");
  auto row = select.Query(std::string_view(type));
  while (row.Next()) names.insert(row.Text(0));
  return names;
}

TEST(MigrationsTest, VersionsAreConsecutiveAndNamedAfterThemselves) {
  const auto migrations = Migrations();
  ASSERT_FALSE(migrations.empty());
  for (std::size_t i = 0; i < migrations.size(); ++i) {
    EXPECT_EQ(migrations[i].version, static_cast<int>(i + 1));
    EXPECT_EQ(std::stoi(std::string(migrations[i].name)), migrations[i].version);
    EXPECT_TRUE(migrations[i].name.ends_with(".sql"));
    EXPECT_NE(migrations[i].sql.find("CREATE"), std::string_view::npos);
  }
  EXPECT_EQ(SupportedVersion(), migrations.back().version);
}

TEST(MigrationsTest, NewFileGetsEveryTableViewAndItsIdentity) {
  Database db = Memory();
  ASSERT_TRUE(Migrate(db, ":memory:").has_value());
  EXPECT_EQ(std::stoi(db.Pragma("user_version")), SupportedVersion());
  EXPECT_EQ(std::stoi(db.Pragma("application_id")), kApplicationId);
  const std::set<std::string> tables = {"episode", "objects",      "keyframes",
                                        "input_chunks", "events",  "track",
                                        "status_names", "commands"};
  EXPECT_EQ(SchemaNames(db, "table"), tables);
  const std::set<std::string> views = {"episode_t", "objects_t",     "track_m",
                                       "events_t",  "keyframes_t", "input_chunks_t",
                                       "commands_t"};
  EXPECT_EQ(SchemaNames(db, "view"), views);
  // Running again finds nothing to do and changes nothing.
  ASSERT_TRUE(Migrate(db, ":memory:").has_value());
  EXPECT_EQ(SchemaNames(db, "table"), tables);
}

TEST(MigrationsTest, StatusNamesTableMatchesTheCode) {
  Database db = Memory();
  ASSERT_TRUE(Migrate(db, ":memory:").has_value());
  Statement select(db, "SELECT status, name FROM status_names ORDER BY status");
  auto row = select.Query();
  int count = 0;
  while (row.Next()) {
    EXPECT_EQ(row.Int(0), count);
    EXPECT_EQ(row.Text(1), StatusName(static_cast<ObjectStatus>(count)));
    ++count;
  }
  EXPECT_EQ(count, static_cast<int>(ObjectStatus::kGone) + 1);
}

TEST(MigrationsTest, NewerFileIsRefusedAndLeftAlone) {
  Database db = Memory();
  db.SetPragma("user_version", SupportedVersion() + 98);
  const auto result = Migrate(db, "/data/episode.sqlite");
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().code, StoreError::Code::kNewerVersion);
  const std::string& message = result.error().message;
  EXPECT_NE(message.find("/data/episode.sqlite"), std::string::npos) << message;
  EXPECT_NE(message.find(std::to_string(SupportedVersion() + 98)), std::string::npos) << message;
  EXPECT_NE(message.find("up to " + std::to_string(SupportedVersion())), std::string::npos)
      << message;
  EXPECT_TRUE(SchemaNames(db, "table").empty());
}

TEST(MigrationsTest, FailedMigrationLeavesThePreviousVersion) {
  Database db = Memory();
  db.Exec("CREATE TABLE episode (x)");  // migration 1 cannot create its own
  const auto result = Migrate(db, "clash.sqlite");
  ASSERT_FALSE(result.has_value());
  EXPECT_NE(result.error().message.find("001_initial.sql"), std::string::npos)
      << result.error().message;
  EXPECT_EQ(db.Pragma("user_version"), "0");
  EXPECT_EQ(db.Pragma("application_id"), "0");
  EXPECT_EQ(SchemaNames(db, "table"), std::set<std::string>{"episode"});
}

TEST(MigrationsTest, ViewsSpeakSecondsMetresAndNames) {
  Database db = Memory();
  ASSERT_TRUE(Migrate(db, ":memory:").has_value());
  db.Exec(R"(
    INSERT INTO episode (singleton, episode_id, scenario, seed, software_version, started_at,
                         dt_ns, keyframe_period, track_period, model, latest_tick)
    VALUES (1, 'e', 's', 7, 'v', 'now', 10000000, 50, 10, x'0102', 1234);
    INSERT INTO objects VALUES (7, 'ball', 0.03, 0, 0, 0, 'blue', 0, 128, 255, 0.2, 150);
    INSERT INTO track VALUES (7, 1234, 1500000, -250000, 30000, 1, -2, 0, 2, 34);
    INSERT INTO events VALUES (1234, 'collided', 7, 9), (1300, 'user_moved', NULL, NULL);
    INSERT INTO keyframes VALUES (50, zeroblob(5000));
    INSERT INTO input_chunks VALUES (101, 100, zeroblob(6000));
  )");
  Statement track(db,
                  "SELECT object, t, x, y, z, vx, vy, status, last_seen_tick, last_seen_t "
                  "FROM track_m");
  auto row = track.Query();
  ASSERT_TRUE(row.Next());
  EXPECT_EQ(row.Text(0), "o7");
  EXPECT_DOUBLE_EQ(row.Real(1), 12.34);
  EXPECT_DOUBLE_EQ(row.Real(2), 1.5);
  EXPECT_DOUBLE_EQ(row.Real(3), -0.25);
  EXPECT_DOUBLE_EQ(row.Real(4), 0.03);
  EXPECT_DOUBLE_EQ(row.Real(5), 1e-6);
  EXPECT_DOUBLE_EQ(row.Real(6), -2e-6);
  EXPECT_EQ(row.Text(7), "occluded");
  EXPECT_EQ(row.Int(8), 1200);
  EXPECT_DOUBLE_EQ(row.Real(9), 12.0);

  Statement events(db, "SELECT t, type, object, other FROM events_t ORDER BY tick");
  auto event = events.Query();
  ASSERT_TRUE(event.Next());
  EXPECT_DOUBLE_EQ(event.Real(0), 12.34);
  EXPECT_EQ(event.Text(1), "collided");
  EXPECT_EQ(event.Text(2), "o7");
  EXPECT_EQ(event.Text(3), "o9");
  ASSERT_TRUE(event.Next());
  EXPECT_TRUE(event.IsNull(2));
  EXPECT_TRUE(event.IsNull(3));

  Statement objects(db, "SELECT object, color_hex, first_t FROM objects_t");
  auto object = objects.Query();
  ASSERT_TRUE(object.Next());
  EXPECT_EQ(object.Text(0), "o7");
  EXPECT_EQ(object.Text(1), "#0080ff");
  EXPECT_DOUBLE_EQ(object.Real(2), 1.5);

  Statement episode(db, "SELECT dt_s, latest_t, model_bytes FROM episode_t");
  auto meta = episode.Query();
  ASSERT_TRUE(meta.Next());
  EXPECT_DOUBLE_EQ(meta.Real(0), 0.01);
  EXPECT_DOUBLE_EQ(meta.Real(1), 12.34);
  EXPECT_EQ(meta.Int(2), 2);

  Statement keyframes(db, "SELECT t, bytes FROM keyframes_t");
  auto keyframe = keyframes.Query();
  ASSERT_TRUE(keyframe.Next());
  EXPECT_DOUBLE_EQ(keyframe.Real(0), 0.5);
  EXPECT_EQ(keyframe.Int(1), 5000);

  Statement chunks(db, "SELECT first_tick, last_tick, first_t, bytes FROM input_chunks_t");
  auto chunk = chunks.Query();
  ASSERT_TRUE(chunk.Next());
  EXPECT_EQ(chunk.Int(1), 200);
  EXPECT_DOUBLE_EQ(chunk.Real(2), 1.01);
  EXPECT_EQ(chunk.Int(3), 6000);
}

TEST(MigrationsTest, EpisodeViewShowsTheSceneAndTheDuration) {
  Database db = Memory();
  ASSERT_TRUE(Migrate(db, ":memory:").has_value());
  db.Exec(R"(
    INSERT INTO episode (singleton, episode_id, scenario, seed, software_version, started_at,
                         dt_ns, keyframe_period, track_period, model, latest_tick, scene, scene_file)
    VALUES (1, 'e', 'scene', 7, 'v', 'now', 10000000, 50, 10, x'0102', 1234, '{"objects":[]}', 'table.json');
  )");
  Statement episode(db, "SELECT duration_s, latest_t, scene_file, scene FROM episode_t");
  auto row = episode.Query();
  ASSERT_TRUE(row.Next());
  EXPECT_DOUBLE_EQ(row.Real(0), 12.34);
  EXPECT_DOUBLE_EQ(row.Real(1), 12.34);
  EXPECT_EQ(row.Text(2), "table.json");
  EXPECT_EQ(row.Text(3), R"({"objects":[]})");
}

TEST(MigrationsTest, Version1FileGainsEmptySceneColumns) {
  Database db = Memory();
  db.Exec(std::string(Migrations()[0].sql).c_str());
  db.SetPragma("user_version", 1);
  db.Exec(R"(
    INSERT INTO episode (singleton, episode_id, scenario, seed, software_version, started_at,
                         dt_ns, keyframe_period, track_period, model, latest_tick)
    VALUES (1, 'old', 'reference', 7, 'v', 'then', 10000000, 50, 10, x'0102', 500);
  )");
  ASSERT_TRUE(Migrate(db, "old.sqlite").has_value());
  EXPECT_EQ(std::stoi(db.Pragma("user_version")), SupportedVersion());
  Statement episode(db, "SELECT episode_id, duration_s, scene IS NULL, scene_file IS NULL FROM episode_t");
  auto row = episode.Query();
  ASSERT_TRUE(row.Next());
  EXPECT_EQ(row.Text(0), "old");
  EXPECT_DOUBLE_EQ(row.Real(1), 5.0);
  EXPECT_EQ(row.Int(2), 1);
  EXPECT_EQ(row.Int(3), 1);
}

}  // namespace
}  // namespace simrip
