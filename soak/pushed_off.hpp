// SimRip — a token the user pushed off the table during a soak, and when the model noticed:
// the first time the robot then looked where it believed the token was, and the tick the model
// judged it gone (the target: within 2 s of that look).
#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "evaluation/truth_file.hpp"
#include "evaluation/visibility.hpp"

namespace simrip {

struct PushedOff {
  int object = -1;              //!< the truth's index
  std::int64_t off_tick = 0;    //!< the first truth sample with it off the table
  std::string model_id;         //!< the model object that stood for it just before; empty for none
  Eigen::Vector3d believed = Eigen::Vector3d::Zero();  //!< where the model last had it, on the table or off
  std::int64_t look_tick = -1;  //!< the robot's first look there after off_tick; -1 for none
  std::int64_t gone_tick = -1;  //!< when the model judged model_id gone; -1 for never
};

//! s after the look within which the model must judge a token pushed off the table gone.
inline constexpr double kNoticeSeconds = 2.0;

//! The first truth sample in [from, to] at which the head camera was at rest (moved under 5 mm
//! and 1 degree since the sample before) with `point` in the inner 80% of its image; -1 for none.
std::int64_t FirstLookAt(TruthFile& truth, const TruthScene& scene, const Eigen::Vector3d& point, std::int64_t from,
                         std::int64_t to);

}  // namespace simrip
