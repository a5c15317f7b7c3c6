// SimRip — the ground-truth log: SQLite tables of the plant's true state, one transaction per commit.
#include "plant/truth_log.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "database/database.hpp"
#include "database/statement.hpp"

namespace simrip {
namespace {

constexpr const char* kSchema = R"sql(
CREATE TABLE truth_scene (  -- the tabletop as scene-file JSON: its true layout, re-runnable as a scene file
  singleton INTEGER PRIMARY KEY CHECK (singleton = 1),
  scene TEXT NOT NULL
);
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
CREATE TABLE truth_contacts (  -- only ticks with a contact, but every such tick, not only truth_poses' samples
  tick INTEGER NOT NULL,    -- an episode tick (10 ms) during any of whose plant steps
  object INTEGER NOT NULL,  -- this object (truth_objects.object) was touched
  part TEXT NOT NULL,       -- by 'finger' (either gripper finger), 'arm' (the robot's links or head) or 'hand' (the user's)
  PRIMARY KEY (object, tick, part)
) WITHOUT ROWID;
CREATE TABLE truth_user_contacts (  -- every tick the robot touched the user's hand
  tick INTEGER NOT NULL,
  part TEXT NOT NULL,         -- the robot's: 'finger' (either gripper finger) or 'arm' (its links or head)
  robot_speed REAL NOT NULL,  -- m/s: the fastest the robot's part moved toward the hand, at a contact
  hand_speed REAL NOT NULL,   -- m/s: the fastest the hand moved toward the robot (who struck whom)
  PRIMARY KEY (tick, part)
) WITHOUT ROWID;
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
  Statement put_contact{db, "INSERT OR IGNORE INTO truth_contacts VALUES (?1,?2,?3)"};
  Statement put_user_contact{db,
                             "INSERT INTO truth_user_contacts VALUES (?1,?2,?3,?4) ON CONFLICT DO UPDATE SET "
                             "robot_speed = max(robot_speed, excluded.robot_speed), hand_speed = max(hand_speed, excluded.hand_speed)"};

  //! The episode tick and plant step of the latest WriteState: the plant's steps since then
  //! belong to the ticks since then, spread evenly (each tick is a whole number of steps).
  struct Sample {
    std::int64_t tick;
    std::int64_t step;
  };
  std::optional<Sample> sampled;
  std::size_t settled = 0;  //!< the plant's contact spells before this one ended before `sampled`
  std::size_t users_written = 0;  //!< the plant's user touches written so far

  //! The plant's touches of the user's hand up to `step` not yet written, each in `tick_of` its step.
  template <typename TickOf>
  void WriteUserTouches(const PlantTruth& truth, std::int64_t step, const TickOf& tick_of) {
    const std::vector<UserTouch>& touches = truth.user_touches();
    for (; users_written < touches.size() && touches[users_written].step <= step; ++users_written) {
      const UserTouch& touch = touches[users_written];
      put_user_contact.Run(tick_of(touch.step), ContactPartName(touch.part), touch.robot_speed, touch.hand_speed);
    }
  }

  void WriteContacts(const PlantTruth& truth, const Sample now) {
    const std::vector<PlantContact>& spells = truth.contacts();
    if (sampled && now.step > sampled->step && now.tick > sampled->tick) {
      const std::int64_t steps = now.step - sampled->step;
      const std::int64_t ticks = now.tick - sampled->tick;
      // The step's tick: steps sampled->step+1 .. +steps/ticks belong to tick sampled->tick+1.
      const auto tick_of = [&](std::int64_t step) {
        return sampled->tick + ((step - sampled->step) * ticks + steps - 1) / steps;
      };
      for (std::size_t i = settled; i < spells.size(); ++i) {
        const PlantContact& spell = spells[i];
        const std::int64_t first = std::max(spell.first_step, sampled->step + 1);
        const std::int64_t last = std::min(spell.last_step, now.step);
        if (first > last) continue;
        const std::string_view part = ContactPartName(spell.part);
        for (std::int64_t tick = tick_of(first); tick <= tick_of(last); ++tick) {
          put_contact.Run(tick, std::int64_t{spell.object}, part);
        }
      }
      WriteUserTouches(truth, now.step, tick_of);
    }
    WriteUserTouches(truth, now.step, [&](std::int64_t) { return now.tick; });  // none sampled before
    // A spell still touching at the latest step may go on; the ones before it are done.
    while (settled < spells.size() && spells[settled].last_step < now.step) ++settled;
    sampled = now;
  }
};

TruthLog::TruthLog(const std::filesystem::path& path) : impl_(std::make_unique<Impl>(path)) { impl_->begin.Run(); }

TruthLog::~TruthLog() {
  try {
    impl_->commit.Run();
  } catch (const SqliteError&) {
    // Truth is for tests; a failure here must not take the recording down with it.
  }
}

void TruthLog::WriteScene(const std::string& scene_json) {
  Statement(impl_->db, "INSERT OR REPLACE INTO truth_scene VALUES (1, ?1)", Statement::kOnce).Run(scene_json);
}

std::optional<std::string> SceneInTruth(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  try {
    Database db(path, SQLITE_OPEN_READONLY);
    Statement select(db, "SELECT scene FROM truth_scene", Statement::kOnce);
    auto row = select.Query();
    if (!row.Next()) return std::nullopt;
    return row.Text(0);
  } catch (const SqliteError&) {
    return std::nullopt;  // not a truth file, or one older than its scene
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
  impl_->WriteContacts(truth, {episode_tick, plant.sensors().tick});
}

void TruthLog::Commit() {
  impl_->commit.Run();
  impl_->begin.Run();
}

}  // namespace simrip
