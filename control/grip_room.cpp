// SimRip — room for the fingers: footprint gaps, the grasp's axis and opening.
#include "control/grip_room.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace simrip {
namespace {

//! The steps in which a grasp's margin narrows from the widest to the least.
constexpr double kMarginStep = 0.001;
//! m of rounding a room may fall short of the wanted one and still count.
constexpr double kRounding = 1e-9;

bool Enough(double room, const GripRoomOptions& options) { return room >= options.room - kRounding; }

struct Candidate {
  FingerSpread spread;
  double room = -std::numeric_limits<double>::infinity();
};

//! The widest spread along `axis` that leaves the wanted room, else the narrowest.
std::optional<Candidate> BestOnAxis(const GripperSpec& gripper, const Footprint& object, int axis,
                                    std::span<const Footprint> others, const GripRoomOptions& options) {
  const double width = object.size[axis];
  if (width + 2.0 * options.min_margin > gripper.max_opening) return std::nullopt;
  Candidate best;
  for (double margin = options.margin; margin >= options.min_margin - kRounding; margin -= kMarginStep) {
    best.spread = {axis, std::min(width + 2.0 * margin, gripper.max_opening)};
    best.room = RoomAround(gripper, object, best.spread, others);
    if (Enough(best.room, options)) break;
  }
  return best;
}

}  // namespace

double Gap(const Footprint& a, const Footprint& b) {
  const Eigen::Vector2d apart = (a.centre - b.centre).cwiseAbs() - (a.size + b.size) / 2.0;
  if (apart.x() <= 0.0 && apart.y() <= 0.0) return apart.maxCoeff();
  return apart.cwiseMax(0.0).norm();
}

std::array<Footprint, 2> FingerFootprints(const GripperSpec& gripper, const Eigen::Vector2d& centre,
                                          const FingerSpread& spread) {
  Eigen::Vector2d size;
  size[spread.axis] = gripper.finger_size.y();  // thickness along the closing axis
  size[1 - spread.axis] = gripper.finger_size.x();
  Eigen::Vector2d out = Eigen::Vector2d::Zero();
  out[spread.axis] = (spread.opening + gripper.finger_size.y()) / 2.0;
  return {Footprint{centre + out, size}, Footprint{centre - out, size}};
}

double RoomAround(const GripperSpec& gripper, const Footprint& object, const FingerSpread& spread,
                  std::span<const Footprint> others) {
  const std::array<Footprint, 2> fingers = FingerFootprints(gripper, object.centre, spread);
  double room = std::numeric_limits<double>::infinity();
  for (const Footprint& other : others) {
    room = std::min({room, Gap(object, other), Gap(fingers[0], other), Gap(fingers[1], other)});
  }
  return room;
}

double RetryOpening(const GripperSpec& gripper, const Footprint& object, const FingerSpread& spread,
                    std::span<const Footprint> others, const GripRoomOptions& options) {
  const auto clear = [&](double opening) {
    for (const Footprint& finger : FingerFootprints(gripper, object.centre, {spread.axis, opening})) {
      for (const Footprint& other : others) {
        if (Gap(finger, other) < 0.0) return false;
      }
    }
    return true;
  };
  double opening = std::min(gripper.max_opening, object.size.norm() + 2.0 * options.min_margin);
  while (opening > spread.opening && !clear(opening)) opening -= kMarginStep;
  return std::max(opening, spread.opening);
}

std::optional<FingerSpread> ChooseGrasp(const GripperSpec& gripper, const Footprint& object,
                                        std::span<const Footprint> others, const GripRoomOptions& options,
                                        const AxisReachable& reachable) {
  const std::optional<Candidate> along_y = BestOnAxis(gripper, object, 1, others, options);
  const std::optional<Candidate> along_x = BestOnAxis(gripper, object, 0, others, options);
  std::vector<FingerSpread> order;  // the better for room first
  if (along_y) order.push_back(along_y->spread);
  if (along_x) {
    const bool x_first = !along_y || (!Enough(along_y->room, options) && along_x->room > along_y->room);
    order.insert(x_first ? order.begin() : order.end(), along_x->spread);
  }
  if (order.empty()) return std::nullopt;
  for (const FingerSpread& spread : order) {
    if (!reachable || reachable(spread.axis)) return spread;
  }
  return order.front();
}

}  // namespace simrip
