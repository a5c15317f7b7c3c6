// SimRip — each placement's rule judged on true outlines sampled along their edges.
#include "soak/placement_judge.hpp"

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

namespace simrip {
namespace {

//! m the outlines of objects put beside each other may be apart, at least and at most.
constexpr double kBesideLeast = 0.01;
constexpr double kBesideMost = 0.03;
//! m the beside gap aims for.
constexpr double kBesideAim = 0.02;
//! m off centre on and between may land.
constexpr double kCentred = 0.01;
//! m further away from the other "away from" must leave the object.
constexpr double kAway = 0.15;
//! m off the mirror image the other side may land.
constexpr double kMirrored = 0.02;
//! m above resting height an object still counts as resting.
constexpr double kResting = 0.005;
//! The widest angle off the side meant, beside.
const double kSideCosine = std::cos(35.0 * std::numbers::pi / 180.0);
//! m either way of the in-line bound (the outlines just overlapping as the viewer sees them)
//! within which the other side may be taken across either line.
constexpr double kInLineBand = 0.01;

//! A block's outline on the table: the convex hull of its eight corners seen from above,
//! counter-clockwise, whatever way it lies (turned, or tipped onto a side).
std::vector<Eigen::Vector2d> BlockOutline(const TrueObject& object, const TruePose& pose) {
  std::vector<Eigen::Vector2d> corners;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1 ? 0.5 : -0.5) * object.size.x(), (i & 2 ? 0.5 : -0.5) * object.size.y(),
                                 (i & 4 ? 0.5 : -0.5) * object.size.z());
    corners.push_back(pose.position.head<2>() + (pose.orientation * corner).head<2>());
  }
  std::ranges::sort(corners, [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  const auto turn = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> hull;  // Andrew's monotone chain: the lower half, then the upper
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t start = hull.size();
    for (const Eigen::Vector2d& p : corners) {
      while (hull.size() >= start + 2 && turn(hull[hull.size() - 2], hull.back(), p) <= 1e-12) hull.pop_back();
      hull.push_back(p);
    }
    hull.pop_back();
    std::ranges::reverse(corners);
  }
  return hull;
}

std::vector<Eigen::Vector2d> EdgePoints(const TrueObject& object, const TruePose& pose) {
  std::vector<Eigen::Vector2d> points;
  const Eigen::Vector2d centre = pose.position.head<2>();
  if (object.shape == "ball") {
    for (int i = 0; i < 360; ++i) {
      const double a = i * std::numbers::pi / 180.0;
      points.push_back(centre + object.size.x() / 2.0 * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
    return points;
  }
  const std::vector<Eigen::Vector2d> hull = BlockOutline(object, pose);
  for (std::size_t edge = 0; edge < hull.size(); ++edge) {
    const Eigen::Vector2d& from = hull[edge];
    const Eigen::Vector2d& to = hull[(edge + 1) % hull.size()];
    for (int i = 0; i < 100; ++i) points.push_back(from + (to - from) * (i / 100.0));
  }
  return points;
}

bool Inside(const Eigen::Vector2d& p, const TrueObject& object, const TruePose& pose) {
  if (object.shape == "ball") return (p - pose.position.head<2>()).norm() <= object.size.x() / 2.0;
  const std::vector<Eigen::Vector2d> hull = BlockOutline(object, pose);
  for (std::size_t edge = 0; edge < hull.size(); ++edge) {
    const Eigen::Vector2d along = hull[(edge + 1) % hull.size()] - hull[edge], to = p - hull[edge];
    if (along.x() * to.y() - along.y() * to.x() < 0.0) return false;  // right of a counter-clockwise edge
  }
  return true;
}

std::string Cm(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f cm", metres * 100.0);
  return text;
}

//! Half a true outline's width across `direction` (a unit vector), the block taken upright.
double HalfWidthAcross(const TrueObject& object, const Eigen::Vector2d& direction) {
  if (object.shape == "ball") return object.size.x() / 2.0;
  return object.size.head<2>().cwiseProduct(direction.cwiseAbs()).sum() / 2.0;
}

//! Height of the centre of an object resting on what lies under it at `floor`.
double RestingHeight(const TrueObject& object, double floor) { return floor + object.size.z() / 2.0; }

}  // namespace

double TrueGap(const TrueObject& a, const TruePose& at_a, const TrueObject& b, const TruePose& at_b) {
  if (Inside(at_a.position.head<2>(), b, at_b) || Inside(at_b.position.head<2>(), a, at_a)) return 0.0;
  double least = std::numeric_limits<double>::infinity();
  const std::vector<Eigen::Vector2d> edge_b = EdgePoints(b, at_b);
  for (const Eigen::Vector2d& p : EdgePoints(a, at_a)) {
    for (const Eigen::Vector2d& q : edge_b) least = std::min(least, (p - q).norm());
  }
  return least;
}

PlacementVerdict JudgePlacement(const PlacementCase& put, std::span<const TrueObject> objects,
                                std::span<const TruePose> settled) {
  const TrueObject& held = objects[put.held];
  const TrueObject& other = objects[put.reference];
  const TruePose& landed = settled[put.held];
  const Eigen::Vector2d at = landed.position.head<2>();
  const Eigen::Vector2d centre = settled[put.reference].position.head<2>();
  const Eigen::Vector2d gaze = (centre - put.viewer).normalized();
  const Eigen::Vector2d left(-gaze.y(), gaze.x());
  const double gap = TrueGap(held, landed, other, settled[put.reference]);
  PlacementVerdict verdict;
  const auto wrong = [&verdict](std::string why) {
    if (verdict.why.empty()) verdict.why = std::move(why);
  };
  const auto beside = [&](std::optional<Eigen::Vector2d> side, const std::string& named) {
    verdict.error = std::abs(gap - kBesideAim);
    if (gap < kBesideLeast || gap > kBesideMost) wrong("the outlines are " + Cm(gap) + " apart, not 1 to 3 cm");
    if (side && (at - centre).normalized().dot(*side) < kSideCosine) wrong("it is not " + named);
  };
  switch (put.placement) {
    case Placement::kOn: {
      verdict.error = (at - centre).norm();
      if (verdict.error > kCentred) wrong(Cm(verdict.error) + " off the other's centre");
      const double top = settled[put.reference].position.z() + other.size.z() / 2.0;
      if (std::abs(landed.position.z() - RestingHeight(held, top)) > kResting) wrong("not resting on the other's top");
      break;
    }
    case Placement::kNextTo: beside(std::nullopt, ""); break;  // toward where it was only when that side had room
    case Placement::kLeftOf: beside(left, "left of it"); break;
    case Placement::kRightOf: beside(-left, "right of it"); break;
    case Placement::kInFrontOf: beside(-gaze, "in front of it"); break;
    case Placement::kBehind: beside(gaze, "behind it"); break;
    case Placement::kBetween: {
      const Eigen::Vector2d mid = (centre + settled[put.second].position.head<2>()) / 2.0;
      verdict.error = (at - mid).norm();
      if (verdict.error > kCentred) wrong(Cm(verdict.error) + " off the midpoint");
      break;
    }
    case Placement::kAwayFrom: {
      const double further = (at - centre).norm() - (put.was - centre).norm();
      verdict.error = std::max(0.0, kAway - further);
      if (further < kAway) wrong("only " + Cm(further) + " further away");
      break;
    }
    case Placement::kOtherSideOf: {
      // Across the line of sight, or, for one in line with the other, past it along the line.
      const Eigen::Vector2d from = put.was - centre;
      const double in_line = HalfWidthAcross(held, left) + HalfWidthAcross(other, left);
      const double sideways = std::abs(from.dot(left));
      std::vector<Eigen::Vector2d> axes;
      if (sideways >= in_line - kInLineBand) axes.push_back(left);
      if (sideways < in_line + kInLineBand) axes.push_back(gaze);
      verdict.error = std::numeric_limits<double>::infinity();
      bool crossed = false;
      for (const Eigen::Vector2d& axis : axes) {
        if ((at - centre).dot(axis) * from.dot(axis) >= 0.0) continue;
        crossed = true;
        verdict.error = std::min(verdict.error, (at - (centre + from - 2.0 * from.dot(axis) * axis)).norm());
      }
      if (!crossed) {
        verdict.error = 0.0;
        wrong("it stayed on the same side");
        break;
      }
      const bool pushed_beside = gap >= kBesideLeast && gap <= kBesideMost;  // a mirror too near the other
      if (verdict.error > kMirrored && !pushed_beside) wrong(Cm(verdict.error) + " off the mirror image");
      break;
    }
    case Placement::kPlace: break;
  }
  if (put.placement != Placement::kOn && landed.position.z() > RestingHeight(held, 0.0) + kResting) {
    wrong("not resting on the table");
  }
  verdict.right = verdict.why.empty();
  return verdict;
}

}  // namespace simrip
