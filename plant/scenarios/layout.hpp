// SimRip — what the built-in scenes share in laying out a tabletop: the token colours, balls and
// blocks for a Scene, the layout's jitter, and the robot's pose for watching a point.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <string_view>

#include "plant/scenarios/scene.hpp"
#include "robot/arm_model.hpp"

namespace simrip {

//! One of the five token colours: "red", "green", "blue", "yellow", "purple".
TrueColour TokenColour(std::string_view name);

//! A ball of `diameter` in a token colour, resting on the table at (x, y).
SceneObject TokenBall(std::string name, std::string_view colour, double diameter, double mass, double x, double y);
//! A cube of edge `edge` in a token colour, resting on the table at (x, y).
SceneObject TokenBlock(std::string name, std::string_view colour, double edge, double mass, double x, double y);

//! The layout's generator for `seed`: a stream apart from the sensor noise's, seeded alike.
std::mt19937_64 LayoutRandom(std::uint64_t seed);
//! Uniform in [−amplitude, amplitude].
double Jitter(std::mt19937_64& random, double amplitude);

//! The target of a drag pulling `ball` along +x, toward the user, that ends with the hand at
//! x = `hand_x` (the hand ends as far past the target as the hook is past the ball's centre).
Eigen::Vector2d DragPointForHandAt(const SceneObject& ball, double hand_x);

//! Joint angles with the camera's optical axis through `look_W`: for a point on the table, from
//! high above it, so the camera sees much of the table; for a point higher up (a face) or one
//! out of that view's reach, the gaze turned from the arm standing straight up. Throws std::runtime_error if the arm cannot face the point.
JointVector WatchPose(const ArmModel& arm, const Eigen::Vector3d& look_W);

}  // namespace simrip
