// SimRip — tests of the ground-truth log written beside an episode.
#include "plant/truth_log.hpp"

#include <sqlite3.h>

#include <gtest/gtest.h>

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

TEST(TruthLogTest, AnExistingFileIsNeverOverwritten) {
  testing::TempEpisodePath path("truth-existing");
  { TruthLog first(path.path()); }
  EXPECT_THROW(TruthLog second(path.path()), std::runtime_error);
}

}  // namespace
}  // namespace simrip
