// SimRip — shared layout helpers.
#include "plant/scenarios/layout.hpp"

#include <array>
#include <stdexcept>
#include <string>

#include "robot/inverse_kinematics.hpp"

namespace simrip {

TrueColour TokenColour(std::string_view name) {
  static const std::array<TrueColour, 5> kColours{{{"red", {200, 30, 30}},
                                                    {"green", {30, 170, 50}},
                                                    {"blue", {40, 60, 220}},
                                                    {"yellow", {230, 210, 40}},
                                                    {"purple", {140, 40, 170}}}};
  for (const TrueColour& colour : kColours) {
    if (colour.name == name) return colour;
  }
  throw std::invalid_argument("no token colour named " + std::string(name));
}

PlantObjectSpec BallOnTable(std::string name, const TrueColour& colour, double diameter, double mass, double x,
                            double y) {
  return {std::move(name), PlantShape::kBall, Eigen::Vector3d::Constant(diameter), mass, colour,
          Eigen::Vector3d(x, y, diameter / 2.0)};
}

PlantObjectSpec BlockOnTable(std::string name, const TrueColour& colour, double edge, double mass, double x, double y) {
  return {std::move(name), PlantShape::kBlock, Eigen::Vector3d::Constant(edge), mass, colour,
          Eigen::Vector3d(x, y, edge / 2.0)};
}

JointVector WatchPose(const ArmModel& arm, const Eigen::Vector3d& look_W) {
  const IkResult r = SolveLookAt(arm, look_W, JointVector::Zero());
  if (!r.ok()) throw std::runtime_error("WatchPose: the arm cannot face the point");
  return r.q;
}

}  // namespace simrip
