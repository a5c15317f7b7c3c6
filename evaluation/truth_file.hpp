// SimRip — reading a truth file (plant/truth_log.hpp) back: the true objects, where they were,
// where the arm was and what touched what. For tests and measurements only; the evaluation
// library is the one reader of truth files besides the plant that writes them.
#pragma once

#include <cstdint>
#include <expected>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "database/database.hpp"
#include "robot/arm_model.hpp"

namespace simrip {

//! One object as the scene laid it out; `index` is the plant's, the truth file's `object`.
struct TrueObject {
  int index = 0;
  std::string name;
  std::string shape;  //!< "ball" or "block"
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  //!< m; a ball's diameter on each axis
  std::string colour;
  double mass = 0.0;
};

struct TruePose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

struct TrueRobot {
  JointVector joints = JointVector::Zero();
  double gripper_opening = 0.0;  //!< m between the fingers
};

//! An episode tick during which the robot ("finger", "arm") or the user ("hand") touched an object.
struct TrueContact {
  std::int64_t tick = 0;
  int object = 0;
  std::string part;
  bool robot() const { return part != "hand"; }
};

//! A tick in which the robot touched the user's hand (plant/truth_log.cpp's truth_user_contacts).
struct TrueUserTouch {
  std::int64_t tick = 0;
  std::string part;          //!< the robot's: "finger" or "arm"
  double robot_speed = 0.0;  //!< m/s the robot's part moved toward the hand
  double hand_speed = 0.0;   //!< m/s the hand moved toward the robot
  //! The robot moved into the hand, rather than the hand into a robot holding still or
  //! slower: faster than 2 cm/s, and at least as fast as the hand.
  bool robot_moved_in() const { return robot_speed > 0.02 && robot_speed >= hand_speed; }
};

class TruthFile {
 public:
  //! Opens `path` read-only; fails naming the file when it is missing or not a truth file.
  static std::expected<TruthFile, std::string> Open(const std::filesystem::path& path);

  const std::vector<TrueObject>& objects() const { return objects_; }
  //! The latest tick sampled so far (poses are sampled at 10 Hz), -1 for none.
  std::int64_t LatestTick();
  //! Each object's pose at the latest sample at or before `tick`, in objects() order.
  std::vector<TruePose> PosesAt(std::int64_t tick);
  //! The arm at the latest sample at or before `tick`.
  std::optional<TrueRobot> RobotAt(std::int64_t tick);
  //! Every contact with from <= tick <= to, in tick order.
  std::vector<TrueContact> Contacts(std::int64_t from, std::int64_t to);
  //! The ticks from `from` to `to` during which the robot touched the user's hand; none from a
  //! truth file older than that record.
  std::vector<TrueUserTouch> UserTouches(std::int64_t from, std::int64_t to);

 private:
  explicit TruthFile(Database db) : db_(std::move(db)) {}
  Database db_;
  std::vector<TrueObject> objects_;
};

}  // namespace simrip
