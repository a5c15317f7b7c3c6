// SimRip — where put sets the held object down for each placement of /v1/commands (on, next
// to, left of, behind, between, away from, the other side of ...): a spot worked out from the
// model's beliefs and the robot's own sense of what it holds, or the reason it cannot be done.
// docs/PLACEMENT.md gives each placement's geometry. Outlines are in W's xy: upright boxes
// with faces along W's axes, or a ball's circle.
#pragma once

#include <expected>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "control/procedures.hpp"
#include "ports/command_sink.hpp"

namespace simrip {

struct Outline {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  //!< m in W's xy
  Eigen::Vector2d size = Eigen::Vector2d::Zero();    //!< m, full extents (a ball's diameter)
  bool round = false;
};

//! The distance between two outlines; negative when they overlap.
double OutlineGap(const Outline& a, const Outline& b);

//! An outline with the name a refusal calls it by ("o3").
struct NamedOutline {
  Outline outline;
  std::string name;
};

//! What the robot knows of the table where it is asked to set the held object down.
struct PlacementScene {
  NamedOutline held;                    //!< centred where it was picked up
  std::vector<NamedOutline> references;  //!< the other object; two for between
  std::vector<NamedOutline> around;      //!< every other object believed near
  Eigen::Vector2d viewer = Eigen::Vector2d::Zero();  //!< whose view left, right, front and back are in
  std::string viewer_name = "the robot";
};

//! The arm's side of a set-down spot (the held object's centre in W's xy).
struct SetDownCheck {
  std::function<bool(const Eigen::Vector2d& spot)> reachable;
  //! The least gap between `others` and the held object at `spot` with its fingers open round it.
  std::function<double(const Eigen::Vector2d& spot, std::span<const Outline> others)> room;
};

//! The check `skills` make: reach and the head's room among `around` (Skills::CanSetDown), and
//! the fingers' room (SetDownRoom).
SetDownCheck CheckOf(const Skills& skills, std::vector<Standing> around = {});

//! m between the outlines of an object put beside another and that other, aimed for.
inline constexpr double kBesideGap = 0.02;
//! m "away from" aims further from the other than where the object was: 15 cm and a margin.
inline constexpr double kAwayFurther = 0.17;

//! Where the held object's centre goes (W's xy) for `placement` (not kPlace), or why it
//! cannot go there: a ball to put on, no room on the side named, out of reach, ...
std::expected<Eigen::Vector2d, std::string> PlacementSpot(Placement placement, const PlacementScene& scene,
                                                          const SetDownCheck& check);

}  // namespace simrip
