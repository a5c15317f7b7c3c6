// SimRip — gestures: joint trajectories sampled while a person moves the arm in training mode,
// replayed later as a path of the grasp point, bent smoothly to start where the arm is and to
// end at a new point.
#pragma once

#include <functional>
#include <vector>

#include "robot/arm_model.hpp"
#include "robot/body_io.hpp"
#include "robot/inverse_kinematics.hpp"

namespace simrip {

struct Gesture {
  std::vector<JointVector> samples;  //!< sensed joint angles, every `period` seconds
  double period = 0.05;
  double duration() const { return samples.empty() ? 0.0 : period * static_cast<double>(samples.size() - 1); }
};

class GestureRecorder {
 public:
  explicit GestureRecorder(double period = 0.05);
  //! Call every control tick; keeps one sample per period.
  void Observe(const Proprioception& sensed);
  const Gesture& gesture() const { return gesture_; }

 private:
  Gesture gesture_;
  int ticks_per_sample_;
  int ticks_ = 0;
};

//! The gesture's grasp-point path (with its approach directions), offset so it begins at
//! `start` and ends at `end`: p'(t) = p(t) + (1 − s)(start − p₀) + s(end − p₁), s minimum-jerk in t.
std::function<ReachTarget(double)> RetargetGesture(const ArmModel& model, const Gesture& gesture,
                                                   const Eigen::Vector3d& start, const Eigen::Vector3d& end);

}  // namespace simrip
