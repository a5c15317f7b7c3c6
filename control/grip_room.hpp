// SimRip — room for the fingers on a crowded table: which way a grasp from above closes and
// how wide the fingers open so they come down clear of the neighbours, and how much room a
// held object set down somewhere leaves with its fingers opening round it.
// Footprints are the objects' outlines on the table in W's xy, upright boxes with faces along
// W's axes (a ball as its square); the open fingers hang lower than most tops, so every
// neighbour counts whatever its height.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <span>

#include <Eigen/Core>

#include "robot/arm_model.hpp"

namespace simrip {

struct Footprint {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  //!< m in W's xy
  Eigen::Vector2d size = Eigen::Vector2d::Zero();    //!< m, full extents along W's x and y
};

//! The distance between two footprints' outlines; negative (the deeper overlap along an axis)
//! when they overlap.
double Gap(const Footprint& a, const Footprint& b);

//! The axis (0: W's x, 1: W's y) the fingers close along, and the gap they open to.
struct FingerSpread {
  int axis = 1;
  double opening = 0.0;  //!< m between the fingers' inner faces
};

//! W's unit axis the fingers close along.
inline Eigen::Vector3d ClosingDirection(const FingerSpread& spread) {
  return spread.axis == 0 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
}

//! Where the two open fingers stand around an object centred at `centre`.
std::array<Footprint, 2> FingerFootprints(const GripperSpec& gripper, const Eigen::Vector2d& centre,
                                          const FingerSpread& spread);

//! The least gap between `object` with its fingers spread around it and any of `others`;
//! +infinity when there are none.
double RoomAround(const GripperSpec& gripper, const Footprint& object, const FingerSpread& spread,
                  std::span<const Footprint> others);

struct GripRoomOptions {
  double margin = 0.015;      //!< m between a face and an open finger when there is room
  double min_margin = 0.006;  //!< m at least, what the belief's and the hand's errors need
  double room = 0.01;         //!< m wanted between the fingers and any neighbour
};

//! Whether the arm can take a grasp closing along an axis (0: W's x, 1: y).
using AxisReachable = std::function<bool(int axis)>;

//! How to grasp `object` among `others`: along W's y when that leaves `room`, else along the
//! axis that leaves more; on each axis the widest opening (between min_margin and margin each
//! side) that leaves `room`, else the narrowest. An axis `reachable` refuses is taken only
//! when the other is too. Nullopt when the object is too wide for the fingers both ways.
std::optional<FingerSpread> ChooseGrasp(const GripperSpec& gripper, const Footprint& object,
                                        std::span<const Footprint> others, const GripRoomOptions& options = {},
                                        const AxisReachable& reachable = {});

//! The opening for a second try at a grasp whose fingers came down on `object` (a block turned
//! on the table is wider across them than believed): its footprint's diagonal and min_margin
//! each side, enough for any turn, narrowed while a finger would stand on one of `others`;
//! never narrower than the first try's `spread`.
double RetryOpening(const GripperSpec& gripper, const Footprint& object, const FingerSpread& spread,
                    std::span<const Footprint> others, const GripRoomOptions& options = {});

}  // namespace simrip
