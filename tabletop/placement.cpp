// SimRip — the set-down spot of each placement: candidates in the order the relation prefers
// them, the first that fits taken, the first one's misfit given as the reason when none does.
#include "tabletop/placement.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>

#include "control/grip_room.hpp"
#include "robot/arm_model.hpp"

namespace simrip {
namespace {

//! m the fingers, opening to let go, keep from the object the held one is put beside: less
//! than room elsewhere, so a put beside along the fingers' axis stays within 3 cm of it.
constexpr double kFingerRoom = 0.004;
//! m a put beside may widen its gap to give the fingers that room.
constexpr double kMostBesideGap = 0.025;
//! m between the outlines, and between the fingers and an outline, of objects not named.
constexpr double kRoom = 0.01;
//! m each side that between needs between the held object and either of the two.
constexpr double kBetweenRoom = 0.005;

Eigen::Vector2d Rotated(const Eigen::Vector2d& v, double degrees) {
  const double a = degrees * std::numbers::pi / 180.0;
  return {std::cos(a) * v.x() - std::sin(a) * v.y(), std::sin(a) * v.x() + std::cos(a) * v.y()};
}

//! Turns of the preferred direction, nearest first: 0, +step, -step, +2 step, ... up to `most`.
std::vector<double> Turns(double step, double most) {
  std::vector<double> turns{0.0};
  for (double turn = step; turn <= most + 1e-9; turn += step) {
    turns.push_back(turn);
    if (turn < 180.0 - 1e-9) turns.push_back(-turn);
  }
  return turns;
}

//! `v` as a unit vector, or `otherwise` when it is too short to have a direction.
Eigen::Vector2d UnitOr(const Eigen::Vector2d& v, const Eigen::Vector2d& otherwise) {
  return v.norm() > 1e-3 ? Eigen::Vector2d(v.normalized()) : otherwise;
}

std::string Centimetres(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f cm", metres * 100.0);
  return text;
}

//! Half an outline's width across `direction` (a unit vector): how far it reaches sideways.
double HalfWidthAcross(const Outline& outline, const Eigen::Vector2d& direction) {
  if (outline.round) return outline.size.x() / 2.0;
  return outline.size.cwiseProduct(direction.cwiseAbs()).sum() / 2.0;
}

//! The held object's outline at `spot`.
Outline At(const Outline& held, const Eigen::Vector2d& spot) { return {spot, held.size, held.round}; }

class SpotFinder {
 public:
  SpotFinder(const PlacementScene& scene, const SetDownCheck& check) : scene_(scene), check_(check) {}

  //! The viewer's line of sight through `other`, on the table.
  Eigen::Vector2d Gaze(const Outline& other) const {
    return UnitOr(other.centre - scene_.viewer, Eigen::Vector2d::UnitX());
  }

  //! Why the held object cannot be set down at `spot`; empty when it can.
  std::string Misfit(const Eigen::Vector2d& spot) const {
    const bool inside = spot.x() >= kWorkspaceXMin && spot.x() <= kWorkspaceXMax && std::abs(spot.y()) <= kWorkspaceHalfY;
    if (!inside) {
      return "that would be outside the workspace the arm shares with the user (x from " + Centimetres(kWorkspaceXMin) +
             " to " + Centimetres(kWorkspaceXMax) + ", |y| up to " + Centimetres(kWorkspaceHalfY) + ")";
    }
    for (const NamedOutline& other : scene_.around) {
      if (OutlineGap(At(scene_.held.outline, spot), other.outline) < kRoom) return other.name + " is in the way";
      const std::array<Outline, 1> one{other.outline};
      if (check_.room(spot, one) < kRoom) return other.name + " is in the way of the fingers";
    }
    if (!check_.reachable(spot)) return "the arm cannot set it down there";
    return {};
  }

  //! The spot along `direction` from `other` where the outlines are `gap` apart.
  Eigen::Vector2d Along(const Outline& other, const Eigen::Vector2d& direction, double gap) const {
    const Outline& held = scene_.held.outline;
    double low = 0.0, high = other.size.norm() + held.size.norm() + gap + 0.01;
    for (int i = 0; i < 60; ++i) {  // the gap grows along the ray, from an overlap at its start
      const double mid = (low + high) / 2.0;
      (OutlineGap(At(held, other.centre + direction * mid), other) < gap ? low : high) = mid;
    }
    return other.centre + direction * high;
  }

  //! Beside `other` along `direction`: kBesideGap apart, wider (to kMostBesideGap) while the
  //! opening fingers would come nearer it than kFingerRoom. `why` hears a misfit.
  std::optional<Eigen::Vector2d> Beside(const NamedOutline& other, const Eigen::Vector2d& direction,
                                        std::string& why) const {
    const std::array<Outline, 1> one{other.outline};
    for (double gap = kBesideGap; gap <= kMostBesideGap + 1e-9; gap += 0.002) {
      const Eigen::Vector2d spot = Along(other.outline, direction, gap);
      if (check_.room(spot, one) < kFingerRoom - 1e-9) continue;
      why = Misfit(spot);
      if (why.empty()) return spot;
      return std::nullopt;
    }
    why = "the fingers would strike " + other.name;
    return std::nullopt;
  }

  //! The first of `directions` beside `other` that fits; `why` hears the first one's misfit.
  std::optional<Eigen::Vector2d> FirstBeside(const NamedOutline& other, std::span<const Eigen::Vector2d> directions,
                                             std::string& why) const {
    std::string first;
    for (const Eigen::Vector2d& direction : directions) {
      std::string misfit;
      if (auto spot = Beside(other, direction, misfit)) return spot;
      if (first.empty()) first = misfit;
    }
    why = first;
    return std::nullopt;
  }

 private:
  const PlacementScene& scene_;
  const SetDownCheck& check_;
};

std::string_view SideName(Placement placement) {
  switch (placement) {
    case Placement::kLeftOf: return "left of";
    case Placement::kRightOf: return "right of";
    case Placement::kInFrontOf: return "in front of";
    case Placement::kBehind: return "behind";
    default: return "beside";
  }
}

using Spot = std::expected<Eigen::Vector2d, std::string>;

Spot NextTo(const PlacementScene& scene, const SpotFinder& finder) {
  const NamedOutline& other = scene.references.front();
  // Toward where the held object was; one picked up on the spot goes the viewer's side.
  const Eigen::Vector2d toward =
      UnitOr(scene.held.outline.centre - other.outline.centre, -finder.Gaze(other.outline));
  std::vector<Eigen::Vector2d> directions;
  for (double turn : Turns(30.0, 180.0)) directions.push_back(Rotated(toward, turn));
  std::string why;
  if (auto spot = finder.FirstBeside(other, directions, why)) return *spot;
  return std::unexpected("there is no room beside " + other.name + " for " + scene.held.name + ": " + why);
}

Spot OnASide(Placement placement, const PlacementScene& scene, const SpotFinder& finder) {
  const NamedOutline& other = scene.references.front();
  const Eigen::Vector2d gaze = finder.Gaze(other.outline);
  const Eigen::Vector2d left(-gaze.y(), gaze.x());
  Eigen::Vector2d side = gaze;  // behind: further along the line of sight
  if (placement == Placement::kInFrontOf) side = -gaze;
  if (placement == Placement::kLeftOf) side = left;
  if (placement == Placement::kRightOf) side = -left;
  std::vector<Eigen::Vector2d> directions;
  for (double turn : Turns(15.0, 15.0)) directions.push_back(Rotated(side, turn));
  std::string why;
  if (auto spot = finder.FirstBeside(other, directions, why)) return *spot;
  return std::unexpected("there is no room " + std::string(SideName(placement)) + " " + other.name + " as " +
                         scene.viewer_name + " sees it: " + why);
}

Spot Between(const PlacementScene& scene, const SpotFinder& finder, const SetDownCheck& check) {
  const NamedOutline& a = scene.references[0];
  const NamedOutline& b = scene.references[1];
  const Eigen::Vector2d mid = (a.outline.centre + b.outline.centre) / 2.0;
  const Outline held = At(scene.held.outline, mid);
  const std::string refused = "there is no room between " + a.name + " and " + b.name + " for " + scene.held.name + ": ";
  if (std::min(OutlineGap(held, a.outline), OutlineGap(held, b.outline)) < kBetweenRoom) {
    // Along the line through the two, the held object needs its width and the room each side.
    const Eigen::Vector2d line = UnitOr(b.outline.centre - a.outline.centre, Eigen::Vector2d::UnitX());
    const double across = held.round ? held.size.x() : held.size.cwiseProduct(line.cwiseAbs()).sum();
    return std::unexpected(refused + "they are " + Centimetres(std::max(0.0, OutlineGap(a.outline, b.outline))) +
                           " apart and it needs " + Centimetres(across + 2.0 * kBetweenRoom));
  }
  const std::array<Outline, 2> both{a.outline, b.outline};
  if (check.room(mid, both) < kFingerRoom) return std::unexpected(refused + "the fingers would strike them");
  if (std::string why = finder.Misfit(mid); !why.empty()) return std::unexpected(refused + why);
  return mid;
}

Spot AwayFrom(const PlacementScene& scene, const SpotFinder& finder) {
  const NamedOutline& other = scene.references.front();
  const Eigen::Vector2d from = scene.held.outline.centre - other.outline.centre;
  const Eigen::Vector2d away = UnitOr(from, -finder.Gaze(other.outline));
  std::string first;
  for (double further : {kAwayFurther, kAwayFurther + 0.05}) {
    for (double turn : Turns(20.0, 180.0)) {
      const Eigen::Vector2d spot = other.outline.centre + Rotated(away, turn) * (from.norm() + further);
      const std::string why = finder.Misfit(spot);
      if (why.empty()) return spot;
      if (first.empty()) first = why;
    }
  }
  return std::unexpected("nowhere the arm can set " + scene.held.name + " down is 15 cm further from " + other.name +
                         " than it was: straight away, " + first);
}

Spot OtherSideOf(const PlacementScene& scene, const SpotFinder& finder) {
  const NamedOutline& other = scene.references.front();
  const Eigen::Vector2d gaze = finder.Gaze(other.outline);
  const Eigen::Vector2d left(-gaze.y(), gaze.x());
  const Eigen::Vector2d from = scene.held.outline.centre - other.outline.centre;
  // Mirrored across the line of sight; one in line with the other (their outlines overlapping
  // as the viewer sees them), across the other's left-right line instead.
  const double reach = HalfWidthAcross(scene.held.outline, left) + HalfWidthAcross(other.outline, left);
  const Eigen::Vector2d axis = std::abs(from.dot(left)) >= reach ? left : gaze;
  const Eigen::Vector2d mirrored = from - 2.0 * from.dot(axis) * axis;
  Eigen::Vector2d spot = other.outline.centre + mirrored;
  std::string why;
  if (OutlineGap(At(scene.held.outline, spot), other.outline) < kBesideGap) {
    // Nearer than beside: the mirror of a spot beside the other, as far out as beside goes.
    if (auto beside = finder.Beside(other, UnitOr(mirrored, gaze), why)) return *beside;
  } else {
    why = finder.Misfit(spot);
    if (why.empty()) return spot;
  }
  return std::unexpected("there is no room on the other side of " + other.name + " as " + scene.viewer_name +
                         " sees it: " + why);
}

}  // namespace

double OutlineGap(const Outline& a, const Outline& b) {
  if (a.round && b.round) return (a.centre - b.centre).norm() - (a.size.x() + b.size.x()) / 2.0;
  if (a.round || b.round) {
    const Outline& circle = a.round ? a : b;
    const Outline& box = a.round ? b : a;
    const Eigen::Vector2d apart = (circle.centre - box.centre).cwiseAbs() - box.size / 2.0;
    const double to_box = apart.x() <= 0.0 && apart.y() <= 0.0 ? apart.maxCoeff() : apart.cwiseMax(0.0).norm();
    return to_box - circle.size.x() / 2.0;
  }
  return Gap(Footprint{a.centre, a.size}, Footprint{b.centre, b.size});
}

SetDownCheck CheckOf(const Skills& skills, std::vector<Standing> around) {
  const auto room = [&skills](const Eigen::Vector2d& spot, std::span<const Outline> others) {
    // The held object's outline (a ball's square: the robot holds sizes, not shapes) and the
    // two fingers opened to let it go.
    const Eigen::Vector2d held = skills.holding() ? Eigen::Vector2d(skills.holding()->size.head<2>()) : Eigen::Vector2d::Zero();
    std::vector<Outline> hand{{spot, held, false}};
    for (const Footprint& finger : FingerFootprints(skills.arm().gripper, spot, skills.ReleaseSpread())) {
      hand.push_back({finger.centre, finger.size, false});
    }
    double least = std::numeric_limits<double>::infinity();
    for (const Outline& part : hand) {
      for (const Outline& other : others) least = std::min(least, OutlineGap(part, other));
    }
    return least;
  };
  return {[&skills, around = std::move(around)](const Eigen::Vector2d& spot) { return skills.CanSetDown(spot, around); },
          room};
}

std::expected<Eigen::Vector2d, std::string> PlacementSpot(Placement placement, const PlacementScene& scene,
                                                          const SetDownCheck& check) {
  const SpotFinder finder(scene, check);
  switch (placement) {
    case Placement::kOn: {
      const NamedOutline& other = scene.references.front();
      if (other.outline.round) return std::unexpected(other.name + " is a ball: nothing stays on top of it");
      return other.outline.centre;
    }
    case Placement::kNextTo: return NextTo(scene, finder);
    case Placement::kLeftOf:
    case Placement::kRightOf:
    case Placement::kInFrontOf:
    case Placement::kBehind: return OnASide(placement, scene, finder);
    case Placement::kBetween: return Between(scene, finder, check);
    case Placement::kAwayFrom: return AwayFrom(scene, finder);
    case Placement::kOtherSideOf: return OtherSideOf(scene, finder);
    case Placement::kPlace: break;
  }
  return std::unexpected(std::string("place takes its point as given"));
}

}  // namespace simrip
