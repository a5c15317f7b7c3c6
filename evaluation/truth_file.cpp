#include "evaluation/truth_file.hpp"

#include "database/statement.hpp"

namespace simrip {

std::expected<TruthFile, std::string> TruthFile::Open(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) return std::unexpected(path.string() + ": no such truth file");
  try {
    TruthFile truth{Database(path, SQLITE_OPEN_READONLY)};
    Statement select(truth.db_, "SELECT object, name, shape, size_x, size_y, size_z, colour, mass FROM truth_objects ORDER BY object",
                     Statement::kOnce);
    for (auto row = select.Query(); row.Next();) {
      truth.objects_.push_back({static_cast<int>(row.Int(0)), row.Text(1), row.Text(2),
                                {row.Real(3), row.Real(4), row.Real(5)}, row.Text(6), row.Real(7)});
    }
    return truth;
  } catch (const SqliteError& error) {
    return std::unexpected(path.string() + ": not a truth file: " + error.what());
  }
}

std::int64_t TruthFile::LatestTick() {
  Statement select(db_, "SELECT coalesce(max(tick), -1) FROM truth_robot", Statement::kOnce);
  auto row = select.Query();
  return row.Next() ? row.Int(0) : -1;
}

std::vector<TruePose> TruthFile::PosesAt(std::int64_t tick) {
  std::vector<TruePose> poses(objects_.size());
  Statement select(db_, R"(
    SELECT object, x, y, z, qw, qx, qy, qz FROM truth_poses p
    WHERE tick = (SELECT max(tick) FROM truth_poses WHERE object = p.object AND tick <= ?1))", Statement::kOnce);
  for (auto row = select.Query(tick); row.Next();) {
    const auto index = static_cast<std::size_t>(row.Int(0));
    if (index >= poses.size()) continue;
    poses[index] = {{row.Real(1), row.Real(2), row.Real(3)},
                    Eigen::Quaterniond(row.Real(4), row.Real(5), row.Real(6), row.Real(7))};
  }
  return poses;
}

std::optional<TrueRobot> TruthFile::RobotAt(std::int64_t tick) {
  Statement select(db_, "SELECT q0, q1, q2, q3, q4, q5, q6, gripper_opening FROM truth_robot WHERE tick <= ?1 ORDER BY tick DESC LIMIT 1",
                   Statement::kOnce);
  auto row = select.Query(tick);
  if (!row.Next()) return std::nullopt;
  TrueRobot robot;
  for (int i = 0; i < kArmJoints; ++i) robot.joints[i] = row.Real(i);
  robot.gripper_opening = row.Real(kArmJoints);
  return robot;
}

std::vector<TrueContact> TruthFile::Contacts(std::int64_t from, std::int64_t to) {
  std::vector<TrueContact> contacts;
  Statement select(db_, "SELECT tick, object, part FROM truth_contacts WHERE tick BETWEEN ?1 AND ?2 ORDER BY tick, object, part",
                   Statement::kOnce);
  for (auto row = select.Query(from, to); row.Next();) {
    contacts.push_back({row.Int(0), static_cast<int>(row.Int(1)), row.Text(2)});
  }
  return contacts;
}

std::vector<TrueUserTouch> TruthFile::UserTouches(std::int64_t from, std::int64_t to) {
  std::vector<TrueUserTouch> touches;
  Statement exists(db_, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'truth_user_contacts'",
                   Statement::kOnce);
  if (!exists.Query().Next()) return touches;
  Statement select(db_,
                   "SELECT tick, part, robot_speed, hand_speed FROM truth_user_contacts WHERE tick BETWEEN ?1 AND ?2 "
                   "ORDER BY tick, part",
                   Statement::kOnce);
  for (auto row = select.Query(from, to); row.Next();) {
    touches.push_back({row.Int(0), row.Text(1), row.Real(2), row.Real(3)});
  }
  return touches;
}

}  // namespace simrip
