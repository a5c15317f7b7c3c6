// SimRip — pieces the scripted scenarios share: palette, object makers, the arm's gesture.
#pragma once

#include <string_view>

#include "scripted/scenario_random.hpp"
#include "world/tick_input.hpp"
#include "world/world_model.hpp"

namespace simrip {

Color PaletteColor(int index);  //!< red, green, blue, yellow, purple, repeating

Observation AppearBall(const Color& color, double radius, double mass, double x, double y);
Observation AppearBlock(const Color& color, double edge, double mass, double x, double y);
Observation SeenMoving(ObjectId id, const Vec3& velocity);
Observation Unseen(ObjectId id, ObjectStatus why);

//! A slow, smooth reaching gesture; `phase` shifts it so scenarios differ.
RobotReading ArmGesture(double t, double phase);

//! The user sits across the table at lateral offset `y`, head swaying slightly.
Vec3 UserHead(double t, double y);

//! Vision runs at 10 Hz: true on the ticks that carry a camera frame at 100 Hz.
inline bool IsFrameTick(Tick tick, const WorldModel& model) {
  const auto period = std::chrono::milliseconds(100) / model.dt;
  return period <= 1 || tick % period == 0;
}

}  // namespace simrip
