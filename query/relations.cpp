// SimRip — spatial relations in a viewer's frame.
#include "query/relations.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>

namespace simrip {
namespace {

constexpr std::array<std::pair<std::string_view, Relation>, 8> kNames{{
    {"left_of", Relation::kLeftOf},
    {"right_of", Relation::kRightOf},
    {"in_front_of", Relation::kInFrontOf},
    {"behind", Relation::kBehind},
    {"near", Relation::kNear},
    {"far", Relation::kFar},
    {"closest_to", Relation::kClosestTo},
    {"between", Relation::kBetween},
}};

Eigen::Vector3d ToEigen(const Vec3& v) { return {v[0], v[1], v[2]}; }


double PlaneDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).head<2>().norm(); }

//! Table-plane distance of o from the line through a and b (from a when they coincide).
double LineDistance(const Eigen::Vector3d& o, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector2d ab = (b - a).head<2>(), ao = (o - a).head<2>();
  const double length = ab.norm();
  return length > 0.0 ? std::abs(ab.x() * ao.y() - ab.y() * ao.x()) / length : ao.norm();
}

//! A ref resolved in V: where it is, and which object it is (none for the viewer).
struct Anchor {
  Eigen::Vector3d p_V = Eigen::Vector3d::Zero();
  std::optional<ObjectId> object;
};

QueryResult<Anchor> Resolve(const WorldView& world, const Eigen::Isometry3d& X_VW, const RelationRef& ref) {
  if (!ref.object) return Anchor{};
  const QueryResult<const ObjectView*> object = PresentObject(world, *ref.object);
  if (!object) return std::unexpected(object.error());
  return Anchor{X_VW * ToEigen((*object)->position), ref.object};
}

std::optional<QueryError> CheckRefs(const RelationQuery& query) {
  const bool between = query.relation == Relation::kBetween;
  if (between && !query.ref2) {
    return BadRequestError("between needs two refs: give ref=A&ref2=B (object ids, or viewer)");
  }
  if (!between && query.ref2) {
    return BadRequestError("ref2 is only for relation=between; " + std::string(RelationName(query.relation)) +
                      " takes one ref");
  }
  if (between && query.ref.object == query.ref2->object) {
    return BadRequestError("ref and ref2 are the same; between needs two different refs");
  }
  return std::nullopt;
}

//! An object viewer named as a ref is the viewer's body, so "in front of o1" seen by o1 is
//! ahead of it, not the side of it facing itself.
RelationQuery AsBody(const ViewerSpec& viewer, RelationQuery query) {
  if (viewer.kind != ViewerKind::kObject) return query;
  if (query.ref.object == viewer.object) query.ref.object.reset();
  if (query.ref2 && query.ref2->object == viewer.object) query.ref2->object.reset();
  return query;
}

}  // namespace

std::optional<Relation> ParseRelation(std::string_view name) {
  for (const auto& [text, relation] : kNames) {
    if (text == name) return relation;
  }
  return std::nullopt;
}

std::string_view RelationName(Relation relation) {
  for (const auto& [text, value] : kNames) {
    if (value == relation) return text;
  }
  std::unreachable();
}

const DistanceBand& DistanceBandFor(const ViewerSpec& viewer, const RelationRef& ref) {
  return !ref.object && viewer.kind != ViewerKind::kObject ? kViewerDistances : kObjectDistances;
}

double RelationMargin(Relation relation, const Eigen::Vector3d& p_VO, const Eigen::Vector3d& p_VRef, bool ref_is_viewer,
                      const DistanceBand& band) {
  const double distance = PlaneDistance(p_VO, p_VRef);
  switch (relation) {
    case Relation::kLeftOf: return p_VO.y() - p_VRef.y();
    case Relation::kRightOf: return p_VRef.y() - p_VO.y();
    // Ahead of the viewer's body is +x; in front of an object is the side facing the viewer.
    case Relation::kInFrontOf: return ref_is_viewer ? p_VO.x() : p_VRef.x() - p_VO.x();
    case Relation::kBehind: return ref_is_viewer ? -p_VO.x() : p_VO.x() - p_VRef.x();
    case Relation::kNear: return band.near - distance;
    case Relation::kFar: return distance - band.far;
    case Relation::kClosestTo:
    case Relation::kBetween: return 0.0;
  }
  std::unreachable();
}

double MarginScore(Relation relation, double margin, const DistanceBand& band) {
  switch (relation) {
    case Relation::kLeftOf:
    case Relation::kRightOf:
    case Relation::kInFrontOf:
    case Relation::kBehind:
      return margin <= kDeadBand ? 0.0 : 1.0 - std::exp(-(margin - kDeadBand) / kDirectionScale);
    // Full marks from half the near distance in (objects a few centimetres apart touch), and
    // from twice the far distance out.
    case Relation::kNear: return std::clamp(margin / (0.5 * band.near), 0.0, 1.0);
    case Relation::kFar: return std::clamp(margin / band.far, 0.0, 1.0);
    case Relation::kClosestTo:
    case Relation::kBetween: return 0.0;
  }
  std::unreachable();
}

double BetweenScore(const Eigen::Vector3d& p_VO, const Eigen::Vector3d& p_VA, const Eigen::Vector3d& p_VB) {
  const Eigen::Vector2d a = p_VA.head<2>(), ab = p_VB.head<2>() - a, ao = p_VO.head<2>() - a;
  const double length = ab.norm();
  if (length <= 2.0 * kDeadBand) return 0.0;
  const double along = ao.dot(ab) / length;
  const double across = LineDistance(p_VO, p_VA, p_VB);
  if (along <= kDeadBand || along >= length - kDeadBand || across >= kBetweenHalfWidth) return 0.0;
  const double s = along / length;
  return (1.0 - across / kBetweenHalfWidth) * std::sqrt(4.0 * s * (1.0 - s));
}

QueryResult<RelationAnswer> Relate(const WorldView& world, const ViewerSpec& viewer, const RelationQuery& asked) {
  const RelationQuery query = AsBody(viewer, asked);
  if (auto refused = CheckRefs(query)) return std::unexpected(*refused);
  const QueryResult<Eigen::Isometry3d> X_WV = ViewerFrameAt(world, viewer);
  if (!X_WV) return std::unexpected(X_WV.error());
  const Eigen::Isometry3d X_VW = X_WV->inverse();
  const QueryResult<Anchor> ref = Resolve(world, X_VW, query.ref);
  if (!ref) return std::unexpected(ref.error());
  Anchor ref2;
  if (query.ref2) {
    const QueryResult<Anchor> resolved = Resolve(world, X_VW, *query.ref2);
    if (!resolved) return std::unexpected(resolved.error());
    ref2 = *resolved;
  }
  const bool ref_is_viewer = !ref->object;
  const DistanceBand& band = DistanceBandFor(viewer, query.ref);
  const std::optional<ObjectId> viewer_object =
      viewer.kind == ViewerKind::kObject ? std::optional<ObjectId>(viewer.object) : std::nullopt;

  RelationAnswer answer;
  answer.X_WV = *X_WV;
  for (const ObjectView& object : world.objects) {
    if (object.status == ObjectStatus::kGone) continue;
    if (object.id == ref->object || object.id == ref2.object || object.id == viewer_object) continue;
    RelationHit hit;
    hit.id = object.id;
    hit.p_VO = X_VW * ToEigen(object.position);
    hit.status = object.status;
    if (query.relation == Relation::kBetween) {
      hit.score = BetweenScore(hit.p_VO, ref->p_V, ref2.p_V);
      hit.distance = LineDistance(hit.p_VO, ref->p_V, ref2.p_V);
    } else {
      hit.distance = PlaneDistance(hit.p_VO, ref->p_V);
      if (query.relation != Relation::kClosestTo) {
        hit.score =
            MarginScore(query.relation, RelationMargin(query.relation, hit.p_VO, ref->p_V, ref_is_viewer, band), band);
      }
    }
    answer.hits.push_back(hit);
  }
  if (query.relation == Relation::kClosestTo && !answer.hits.empty()) {
    // Every candidate is in the answer; the score says how near to being the closest it is.
    const double closest = std::ranges::min(answer.hits, {}, &RelationHit::distance).distance;
    for (RelationHit& hit : answer.hits) hit.score = std::exp(-(hit.distance - closest) / kClosestScale);
  }
  std::erase_if(answer.hits, [](const RelationHit& hit) { return hit.score <= 0.0; });
  std::ranges::sort(answer.hits, [](const RelationHit& a, const RelationHit& b) {
    return a.score != b.score ? a.score > b.score : a.id < b.id;
  });
  return answer;
}

}  // namespace simrip
