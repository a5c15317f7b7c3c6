#include "plant/truth_log.hpp"

#include <sqlite3.h>

#include <stdexcept>

#include "schema/database.hpp"
#include "schema/statement.hpp"

namespace simrip {
namespace {

constexpr const char* kSchema = R"sql(
CREATE TABLE truth_objects (
  object INTEGER PRIMARY KEY,  -- the plant's index, in the order objects were laid out
  name TEXT NOT NULL, shape TEXT NOT NULL,
  size_x REAL NOT NULL, size_y REAL NOT NULL, size_z REAL NOT NULL,  -- metres; balls: diameter
  colour TEXT NOT NULL, r INTEGER NOT NULL, g INTEGER NOT NULL, b INTEGER NOT NULL,
  mass REAL NOT NULL                                               -- kilograms
);
CREATE TABLE truth_poses (
  tick INTEGER NOT NULL, object INTEGER NOT NULL,  -- episode ticks (10 ms)
  x REAL NOT NULL, y REAL NOT NULL, z REAL NOT NULL,  -- metres in W
  qw REAL NOT NULL, qx REAL NOT NULL, qy REAL NOT NULL, qz REAL NOT NULL,
  PRIMARY KEY (object, tick)
) WITHOUT ROWID;
CREATE TABLE truth_robot (
  tick INTEGER PRIMARY KEY,
  q0 REAL, q1 REAL, q2 REAL, q3 REAL, q4 REAL, q5 REAL, q6 REAL,  -- noiseless joint angles
  gripper_opening REAL
);
)sql";

//! A new truth file with its tables; refuses to overwrite one.
Database CreateTruthFile(const std::filesystem::path& path) {
  if (std::filesystem::exists(path)) {
    throw std::runtime_error(path.string() + ": already exists; refusing to overwrite ground truth");
  }
  Database db(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  db.Exec("PRAGMA journal_mode = WAL");
  db.Exec(kSchema);
  return db;
}

}  // namespace

std::filesystem::path TruthPathFor(const std::filesystem::path& episode) {
  std::filesystem::path truth = episode;
  truth.replace_extension(".truth.db");
  return truth;
}

struct TruthLog::Impl {
  explicit Impl(const std::filesystem::path& path) : db(CreateTruthFile(path)) {}
  Database db;
  Statement begin{db, "BEGIN"};
  Statement commit{db, "COMMIT"};
  Statement put_object{db, "INSERT INTO truth_objects VALUES (?1,?2,?3,?4,?5,?6,?7,?8,?9,?10,?11)", Statement::kOnce};
  Statement put_pose{db, "INSERT OR REPLACE INTO truth_poses VALUES (?1,?2,?3,?4,?5,?6,?7,?8,?9)"};
  Statement put_robot{db, "INSERT OR REPLACE INTO truth_robot VALUES (?1,?2,?3,?4,?5,?6,?7,?8,?9)"};
};

TruthLog::TruthLog(const std::filesystem::path& path) : impl_(std::make_unique<Impl>(path)) { impl_->begin.Run(); }

TruthLog::~TruthLog() {
  try {
    impl_->commit.Run();
  } catch (const SqliteError&) {
    // Truth is for tests; a failure here must not take the recording down with it.
  }
}

void TruthLog::WriteObjects(const Plant& plant) {
  const PlantTruth truth(plant);
  for (PlantObjectIndex i = 0; i < truth.object_count(); ++i) {
    const PlantObjectSpec& spec = truth.object_spec(i);
    const auto& rgb = spec.colour.rgb;
    impl_->put_object.Run(std::int64_t{i}, spec.name, std::string(spec.shape == PlantShape::kBall ? "ball" : "block"),
                          spec.size.x(), spec.size.y(), spec.size.z(), spec.colour.name, std::int64_t{rgb[0]},
                          std::int64_t{rgb[1]}, std::int64_t{rgb[2]}, spec.mass);
  }
}

void TruthLog::WriteState(const Plant& plant, std::int64_t episode_tick) {
  const PlantTruth truth(plant);
  for (PlantObjectIndex i = 0; i < truth.object_count(); ++i) {
    const ObjectTruth object = truth.object(i);
    const Eigen::Quaterniond& q = object.orientation;
    impl_->put_pose.Run(episode_tick, std::int64_t{i}, object.position.x(), object.position.y(), object.position.z(),
                        q.w(), q.x(), q.y(), q.z());
  }
  const JointVector angles = truth.joint_angles();
  impl_->put_robot.Run(episode_tick, angles[0], angles[1], angles[2], angles[3], angles[4], angles[5], angles[6],
                       truth.gripper_opening());
}

void TruthLog::Commit() {
  impl_->commit.Run();
  impl_->begin.Run();
}

}  // namespace simrip
