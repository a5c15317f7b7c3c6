// SimRip — a tabletop as data: the objects on the table, where the user sits, where the robot
// looks, and a simple timed script for both. Every built-in tabletop scenario is a Scene built
// from its seed, and a scene file (plant/scenarios/scene_file.hpp) is one written as JSON, so
// there is one way to describe a tabletop; TabletopScenario runs any of them.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "plant/plant_config.hpp"

namespace simrip {

//! One passive object, resting on the table at the start.
struct SceneObject {
  std::string name;  //!< unique within the scene; the script names objects by it
  PlantShape shape = PlantShape::kBlock;
  Eigen::Vector3d size{0.05, 0.05, 0.05};  //!< blocks: edge lengths; balls: the diameter, thrice
  TrueColour colour;                       //!< name empty when the file gave RGB
  double mass = 0.1;                       //!< kg
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  //!< centre over the table, in W; it rests on the top
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  //!< m/s at the start
  bool operator==(const SceneObject&) const = default;
};

//! One timed step of the script. A user action's motions join the hand's queue at `at` (after
//! whatever the hand is still doing); a robot action's procedure joins the robot's queue at
//! `at` (it starts when the robot is idle). So "wait" then an action at the same `at` delays it.
struct SceneAction {
  enum class Kind : std::uint8_t {
    kUserWait,   //!< the hand rests for `seconds`
    kPush,       //!< the fingers push `object` along the line to `point` (x, y), hand at `speed`
    kDrag,       //!< the palm presses on `object` and drags it to `point` (x, y) at `speed`
    kHover,      //!< the hand moves to `point`, stays `seconds`, goes back to rest
    kMoveSeat,   //!< the user walks to seat `seat` over `seconds`, the hand going along
    kRobotWait,  //!< the robot holds its pose for `seconds`
    kLookAt,     //!< the robot turns its head camera to `point`
    kWeigh,      //!< the robot grasps `object` where the scene put it, weighs it, puts it back
  };
  Kind kind = Kind::kUserWait;
  double at = 0.0;  //!< seconds from the start
  double seconds = 0.0;
  std::string object;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double seat = 0.0;
  double speed = 0.0;  //!< m/s of the hand
  //! A user action that does not hold the clock: in lock-step, time runs only for the robot's
  //! commands and a client's waits, and this action plays when they bring it to `at`, so the
  //! user acts while the robot is busy. Makes no difference at real-time pace.
  bool amid_commands = false;
  bool operator==(const SceneAction&) const = default;
};

struct Scene {
  std::string name;         //!< a built-in scenario's name, or the file's own (default: its stem)
  std::string description;  //!< one line, may be empty
  double seconds = 10.0;    //!< the episode's default length
  double seat = 0.0;        //!< y of the user's seat along the far side, in W
  Eigen::Vector3d look_at = Eigen::Vector3d::Zero();  //!< the robot watches this point at the start
  render::Light light = RoomLight();                   //!< how the head camera sees the table lit
  std::vector<LightChange> light_changes;              //!< the light's later changes, in time order
  CameraDrift camera_drift;                            //!< the head camera's exposure and white balance
  std::vector<SceneObject> objects;
  std::vector<SceneAction> actions;  //!< the user's and the robot's, each actor's in time order
  bool operator==(const Scene&) const = default;
};

//! True for the actions the user's hand or seat carries out; the rest are the robot's.
inline bool IsUserAction(SceneAction::Kind kind) {
  return kind == SceneAction::Kind::kUserWait || kind == SceneAction::Kind::kPush ||
         kind == SceneAction::Kind::kDrag || kind == SceneAction::Kind::kHover ||
         kind == SceneAction::Kind::kMoveSeat;
}

}  // namespace simrip
