// SimRip — the user's hand as the robot last saw it, and whether it lies in the arm's way.
// The robot knows the hand only from its camera: each frame brings where the hand was seen
// on the table (a zone round it) or that no hand was seen. A hand once seen counts as there
// until a few frames in a row that take in its place show none, so one missed detection does
// not send the arm on; a hand out of view (above the head, say, as the arm comes down
// under it) is not gone for that, and is only given up after some seconds unseen.
#pragma once

#include <functional>
#include <optional>

#include <Eigen/Core>

namespace simrip {

//! Where the user's hand is, on the table's plane.
struct HandZone {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  //!< m in W's xy
  double radius = 0.0;                               //!< m round the centre the hand covers
};

struct HandWatchOptions {
  double clearance = 0.05;  //!< m the arm's way keeps from the hand's zone
  //! m: the least radius a zone is given, about the palm's half diagonal, since a hand the
  //! image's border cuts shows less of itself than there is.
  double least_radius = 0.06;
  //! m: the most, a hand and its fingers' reach: a box cast at a grazing angle (a hand raised
  //! high, seen from low down) spreads far wider on the table than the hand is.
  double most_radius = 0.15;
  //! m above the table: a way entirely higher passes over a hand at a token's height (a look's
  //! vantage is 0.30 m up or more; a hover over a token, lower).
  double ceiling = 0.20;
  int frames_to_forget = 3;  //!< frames in a row taking in its place without it: it is gone
  //! Frames (10 a second) without it, its place out of view, before it counts as gone anyway.
  int unseen_frames_to_forget = 50;
  //! m: the heights a hand is looked for at over its zone's centre, from one on a token to
  //! one at rest; its place is in view when both are.
  double low = 0.03, high = 0.20;
};

//! What one camera frame showed of the user's hand.
struct HandNews {
  std::optional<HandZone> seen;  //!< where it was seen; nullopt: not in this frame
  //! Whether the frame took in a point of W (null: nothing), so a hand there would have shown.
  std::function<bool(const Eigen::Vector3d&)> in_view;
};

class HandWatch {
 public:
  explicit HandWatch(const HandWatchOptions& options = {}) : options_(options) {}

  //! One camera frame's news: where the hand was seen (its radius kept to least..most), or
  //! that the frame showed none.
  void See(const HandNews& news);
  //! Whether the straight way from `from` to `to` (points in W) comes within the clearance of
  //! the hand's zone, in the table's plane, anywhere it runs below the ceiling.
  bool InTheWay(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const;
  //! The hand as the robot believes it now, if it believes one is there.
  const std::optional<HandZone>& hand() const { return hand_; }

 private:
  HandWatchOptions options_;
  std::optional<HandZone> hand_;
  int frames_without_ = 0;  //!< in a row, its place in view
  int frames_unseen_ = 0;   //!< since it was last seen
};

}  // namespace simrip
