// SimRip — the user's script: what the person across the table does with their hand and seat,
// step by step. Pure timing and targets; plant/user_body.hpp turns each step's command into
// forces on the hand, so objects move only through contact.
#pragma once

#include <deque>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "plant/plant_config.hpp"

namespace simrip {

//! What the hand's servo aims for during one step.
struct HandCommand {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();    //!< the hand frame's origin, in W
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  //!< of the target, m/s
  double yaw = 0.0;                                    //!< rad about W's z
  std::optional<double> press;  //!< N: height is not servoed; the hand bears down with this force
};

struct UserCommand {
  Eigen::Vector3d head_W = Eigen::Vector3d::Zero();
  HandCommand hand;
};

//! Where to put the hand's origin so its fingers hang just behind a ball (on the side away
//! from `yaw`'s pulling direction, `gap` clear of it) and its palm is `above` over the ball's top.
Eigen::Vector3d HandBehindBall(const UserSpec& spec, const Eigen::Vector3d& centre, double radius, double yaw,
                               double gap = 0.003, double above = 0.0);

//! Motions run one after another; the seat moves alongside them. Every builder returns *this.
class UserScript {
 public:
  explicit UserScript(const UserSpec& spec);

  //! Moves the hand with minimum jerk to `point`, turning it to `yaw` (default: as it is).
  UserScript& MoveHand(const Eigen::Vector3d& point, double duration, std::optional<double> yaw = {});
  //! Lets the hand down onto whatever is below, bearing down with `force`; later drags keep
  //! pressing until a Lift.
  UserScript& Press(double force, double duration);
  //! Slides the hand through the horizontal `path` at an average `speed` (minimum jerk over the
  //! whole length), pressing if a Press is in force, else at the current height.
  UserScript& Drag(const std::vector<Eigen::Vector2d>& path, double speed);
  //! Stops pressing and raises the hand by `height` from where it really is.
  UserScript& Lift(double height, double duration);
  UserScript& Wait(double duration);
  //! Slides the seat, and the head with it, to `y` over `duration`, alongside the hand's motions.
  void MoveSeat(double y, double duration);

  //! True when no hand motion is queued or running and the seat is still.
  bool idle() const;
  double seat_y() const { return seat_now_; }

  //! Called by the plant once per step with the hand's true position: the command for the step.
  UserCommand Next(const Eigen::Vector3d& hand_W);

 private:
  enum class Kind { kMove, kPress, kDrag, kLift, kWait };
  struct Motion {
    Kind kind = Kind::kWait;
    Eigen::Vector3d point = Eigen::Vector3d::Zero();  //!< move: the end; lift: (0, 0, height)
    std::optional<double> yaw;
    double duration = 0.0;
    double force = 0.0;                 //!< press: N; drag: the average speed, m/s
    std::vector<Eigen::Vector2d> path;  //!< drag: the start, then the given points
    double length = 0.0;                //!< drag: along the path
  };
  void Begin(Motion& motion, const Eigen::Vector3d& hand_W);
  Eigen::Vector3d Sample(const Motion& motion, double t) const;

  UserSpec spec_;
  std::deque<Motion> queue_;
  bool begun_ = false;
  std::int64_t motion_steps_ = 0;  //!< steps into the running motion
  Eigen::Vector3d start_;          //!< the target when the running motion began
  double start_yaw_ = 0.0;
  Eigen::Vector3d target_;
  double yaw_ = 0.0;
  std::optional<double> press_;
  double seat_from_ = 0.0, seat_to_ = 0.0, seat_now_ = 0.0;
  std::int64_t seat_steps_ = 0, seat_total_ = 0;
};

}  // namespace simrip
