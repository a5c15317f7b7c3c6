// SimRip — one builder per script action, for scenes written in code (the built-ins, tests):
// each names just what its kind takes, `at` last (default: at the start).
#pragma once

#include <string>

#include <Eigen/Core>

#include "plant/scenarios/scene.hpp"

namespace simrip {

SceneAction UserWait(double seconds, double at = 0.0);
SceneAction Push(std::string object, const Eigen::Vector2d& to, double speed, double at = 0.0);
SceneAction Drag(std::string object, const Eigen::Vector2d& to, double speed, double at = 0.0);
SceneAction Hover(const Eigen::Vector3d& point, double seconds, double at = 0.0);
SceneAction MoveSeat(double seat, double seconds, double at = 0.0);
SceneAction RobotWait(double seconds, double at = 0.0);
SceneAction LookAt(const Eigen::Vector3d& point, double at = 0.0);
SceneAction Weigh(std::string object, double at = 0.0);

}  // namespace simrip
