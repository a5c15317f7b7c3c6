// SimRip — the user's hand as the robot last saw it, and whether it lies in the arm's way.
// The robot knows the hand only from its camera: each frame brings where the hand was seen
// on the table (a zone round it) or that no hand was seen. A hand once seen counts as there
// until a few frames in a row show none, so one missed detection does not send the arm on.
#pragma once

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
  int frames_to_forget = 3;  //!< frames in a row without the hand before it counts as gone
};

class HandWatch {
 public:
  explicit HandWatch(const HandWatchOptions& options = {}) : options_(options) {}

  //! One camera frame's news: where the hand was seen (its radius kept to least..most), or
  //! nullopt when the frame showed none.
  void See(const std::optional<HandZone>& seen);
  //! Whether the straight way from `from` to `to` (points in W) comes within the clearance of
  //! the hand's zone, in the table's plane, anywhere it runs below the ceiling.
  bool InTheWay(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const;
  //! The hand as the robot believes it now, if it believes one is there.
  const std::optional<HandZone>& hand() const { return hand_; }

 private:
  HandWatchOptions options_;
  std::optional<HandZone> hand_;
  int frames_without_ = 0;
};

}  // namespace simrip
