// SimRip — what the scenarios share in laying out a tabletop: the colours, object specs
// resting on the table, and the robot's pose for watching a region of it.
#pragma once

#include <string_view>

#include "plant/plant_config.hpp"
#include "robot/arm_model.hpp"

namespace simrip {

//! One of the five token colours: "red", "green", "blue", "yellow", "purple".
TrueColour TokenColour(std::string_view name);

//! A ball of `diameter` resting on the table at (x, y).
PlantObjectSpec BallOnTable(std::string name, const TrueColour& colour, double diameter, double mass, double x,
                            double y);
//! A cube of edge `edge` resting on the table at (x, y), faces along W's axes.
PlantObjectSpec BlockOnTable(std::string name, const TrueColour& colour, double edge, double mass, double x, double y);

//! Joint angles with the camera's optical axis through `look_W`, solved from the arm standing
//! straight up (so the head rises high over the table and sees much of it). Throws
//! std::runtime_error if the arm cannot face the point.
JointVector WatchPose(const ArmModel& arm, const Eigen::Vector3d& look_W);

}  // namespace simrip
