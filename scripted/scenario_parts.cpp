#include "scripted/scenario_parts.hpp"

#include <array>
#include <cmath>

namespace simrip {

Color PaletteColor(int index) {
  static const std::array<Color, 5> kPalette = {{
      {"red", {220, 40, 40}},
      {"green", {40, 170, 60}},
      {"blue", {40, 80, 220}},
      {"yellow", {230, 200, 40}},
      {"purple", {140, 60, 170}},
  }};
  return kPalette[static_cast<std::size_t>(index) % kPalette.size()];
}

Observation AppearBall(const Color& color, double radius, double mass, double x, double y) {
  Observation o;
  o.kind = ObservationKind::kAppear;
  o.properties = {Shape::kBall, radius, {}, color, mass};
  o.position = Vec3{x, y, radius};
  return o;
}

Observation AppearBlock(const Color& color, double edge, double mass, double x, double y) {
  Observation o;
  o.kind = ObservationKind::kAppear;
  o.properties = {Shape::kBlock, 0.0, {edge, edge, edge}, color, mass};
  o.position = Vec3{x, y, edge / 2.0};
  return o;
}

Observation SeenMoving(ObjectId id, const Vec3& velocity) {
  Observation o;
  o.kind = ObservationKind::kUpdate;
  o.object = id;
  o.velocity = velocity;
  return o;
}

Observation Unseen(ObjectId id, ObjectStatus why) {
  Observation o;
  o.kind = ObservationKind::kUnseen;
  o.object = id;
  o.unseen_status = why;
  return o;
}

RobotReading ArmGesture(double t, double phase) {
  static constexpr std::array<double, kJointCount> kHome = {0.0, 0.7, 0.0, 1.1, 0.0, 0.9, 0.0};
  static constexpr std::array<double, kJointCount> kAmplitude = {0.6, 0.15, 0.3, 0.2, 0.4, 0.2, 0.5};
  static constexpr std::array<double, kJointCount> kFrequency = {0.10, 0.13, 0.07, 0.11, 0.17, 0.09, 0.2};
  RobotReading reading;
  for (int i = 0; i < kJointCount; ++i) {
    const double angle = 2.0 * M_PI * kFrequency[i] * t + phase + i;
    reading.joints[i] = static_cast<float>(kHome[i] + kAmplitude[i] * std::sin(angle));
    // What the series-elastic actuators would sense: holding the arm against gravity, plus
    // the torque that accelerates it.
    reading.forces[i] = static_cast<float>(2.0 * std::cos(kHome[i]) + 0.3 * std::cos(angle));
  }
  reading.gripper = 0.0f;
  return reading;
}

Vec3 UserHead(double t, double y) {
  return {0.75, y + 0.03 * std::sin(0.5 * t), 0.35 + 0.01 * std::sin(0.9 * t)};
}

}  // namespace simrip
