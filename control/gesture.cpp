// SimRip — recording and retargeting gestures.
#include "control/gesture.hpp"

#include <algorithm>
#include <cmath>

#include "control/min_jerk.hpp"
#include "robot/kinematics.hpp"

namespace simrip {

GestureRecorder::GestureRecorder(double period)
    : ticks_per_sample_(std::max(1, static_cast<int>(std::lround(period / kControlPeriodSeconds)))) {
  gesture_.period = ticks_per_sample_ * kControlPeriodSeconds;
}

void GestureRecorder::Observe(const Proprioception& sensed) {
  if (ticks_++ % ticks_per_sample_ == 0) gesture_.samples.push_back(sensed.joint_angles);
}

std::function<ReachTarget(double)> RetargetGesture(const ArmModel& model, const Gesture& gesture,
                                                   const Eigen::Vector3d& start, const Eigen::Vector3d& end) {
  std::vector<ReachTarget> points;
  points.reserve(gesture.samples.size());
  for (const JointVector& q : gesture.samples) {
    const ArmFrames f = ForwardKinematics(model, q);
    points.push_back({f.grasp_W, f.approach(), std::nullopt});
  }
  const Eigen::Vector3d shift_start = start - points.front().position;
  const Eigen::Vector3d shift_end = end - points.back().position;
  const double period = gesture.period;
  const double duration = gesture.duration();
  return [points, shift_start, shift_end, period, duration](double t) {
    const double x = std::clamp(t / period, 0.0, static_cast<double>(points.size() - 1));
    const auto i = std::min(static_cast<std::size_t>(x), points.size() - 1);
    const std::size_t j = std::min(i + 1, points.size() - 1);
    const double f = x - static_cast<double>(i);
    ReachTarget target = points[i];
    target.position = (1.0 - f) * points[i].position + f * points[j].position;
    target.approach = ((1.0 - f) * *points[i].approach + f * *points[j].approach).normalized();
    const double s = MinJerk(t, duration);
    target.position += (1.0 - s) * shift_start + s * shift_end;
    return target;
  };
}

}  // namespace simrip
