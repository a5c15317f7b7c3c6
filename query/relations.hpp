// SimRip — spatial relations in a viewer's frame: "what is left of the red ball from my view".
//
// Everything is compared in V (query/viewer.hpp) and in the table plane (V's x-y): heights of
// eyes and objects differ, and on a table "left", "in front" and "near" are about the layout.
//
// Directional relations are deictic, as people use them across a table:
//   left_of / right_of   p_VO.y − p_VRef.y beyond ±kDeadBand
//   in_front_of / behind ref = viewer: the object ahead of (p_VO.x > kDeadBand) or behind
//                        (p_VO.x < −kDeadBand) the viewer's body; ref = an object: nearer to the
//                        viewer than the ref (p_VRef.x − p_VO.x > kDeadBand), or farther.
// Each is a margin in metres; a margin inside the dead band is "neither", so two objects side by
// side in depth are neither left nor right of each other. The score rises from 0 at the band's
// edge as 1 − exp(−(margin − kDeadBand) / kDirectionScale), so it orders "how clearly".
//
// Candidates are every object the model believes is on the table at t, out_of_view and occluded
// included (the model stands by their positions); gone objects, the refs and an object viewer
// are left out.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "query/query_service.hpp"
#include "query/viewer.hpp"

namespace simrip {

enum class Relation { kLeftOf, kRightOf, kInFrontOf, kBehind, kNear, kFar, kClosestTo, kBetween };

//! The names a request may give, for error messages.
inline constexpr std::string_view kRelationNames =
    "left_of, right_of, in_front_of, behind, near, far, closest_to, between";

//! "left_of" ... "between" as a Relation; nullopt for anything else.
std::optional<Relation> ParseRelation(std::string_view name);

//! The API's name of a relation.
std::string_view RelationName(Relation relation);

//! Metres: directional margins within this are "neither". Twice the mental model's median
//! position error (about 1 cm, tests/perception/tabletop_accuracy_test) and a third of the
//! smallest token (4 cm), as CLEVR's 0.2 is of its objects: smaller would let estimation noise
//! flip verdicts between objects that are side by side; larger would call clearly offset
//! neighbours "neither". A length, not an angle, because errors are lengths at any distance.
inline constexpr double kDeadBand = 0.02;

//! Metres beyond the dead band at which a directional score reaches 1 − 1/e.
inline constexpr double kDirectionScale = 0.10;

//! Table-plane distances, metres: near holds below `near`, far above `far`, neither between.
struct DistanceBand {
  double near = 0.0;
  double far = 0.0;
};

//! Between objects: touching to a hand's width apart is near; beyond two hands' widths is far.
inline constexpr DistanceBand kObjectDistances{0.15, 0.30};
//! From the viewer's body: within a seated person's easy reach (0.5 m) is near; past about
//! the middle of the 0.9 m table as seen from its edge (0.8 m) is far.
inline constexpr DistanceBand kViewerDistances{0.50, 0.80};

//! Metres from the line through the two refs within which an object counts as between them.
inline constexpr double kBetweenHalfWidth = 0.06;

//! Metres beyond the closest distance at which a closest_to score falls to 1/e.
inline constexpr double kClosestScale = 0.10;

//! What a relation is measured against.
struct RelationRef {
  std::optional<ObjectId> object;  //!< nullopt: the viewer's own body (V's origin)
};

struct RelationQuery {
  Relation relation = Relation::kLeftOf;
  RelationRef ref;
  std::optional<RelationRef> ref2;  //!< between only: the other end
};

//! One object for which the relation holds.
struct RelationHit {
  ObjectId id = 0;
  double score = 0.0;                             //!< in (0, 1]
  Eigen::Vector3d p_VO = Eigen::Vector3d::Zero();  //!< the object in V
  double distance = 0.0;  //!< metres in the table plane from the ref (between: from the refs' line)
  ObjectStatus status = ObjectStatus::kVisible;
};

struct RelationAnswer {
  Eigen::Isometry3d X_WV = Eigen::Isometry3d::Identity();
  std::vector<RelationHit> hits;  //!< best score first, ties by id
};

//! The distances near and far are judged by: kViewerDistances from a person's or the robot's
//! body, kObjectDistances from an object (an object viewer's body included).
const DistanceBand& DistanceBandFor(const ViewerSpec& viewer, const RelationRef& ref);

//! Signed metres by which an object at p_VO satisfies a directional or distance relation
//! against a ref at p_VRef (both in V): directional ones hold when it exceeds kDeadBand, near and
//! far when it exceeds 0. Not defined for closest_to and between, which compare several objects.
double RelationMargin(Relation relation, const Eigen::Vector3d& p_VO, const Eigen::Vector3d& p_VRef, bool ref_is_viewer,
                      const DistanceBand& band);

//! The graded score in [0, 1] of a margin from RelationMargin; 0 when the relation does not
//! hold. Near rises to 1 at half the near distance, far at twice the far distance.
double MarginScore(Relation relation, double margin, const DistanceBand& band);

//! How squarely p_VO lies between p_VA and p_VB in the table plane, in [0, 1]: 0 outside the
//! band of kBetweenHalfWidth about the segment or within kDeadBand of either end; 1 on the
//! segment's midpoint.
double BetweenScore(const Eigen::Vector3d& p_VO, const Eigen::Vector3d& p_VA, const Eigen::Vector3d& p_VB);

//! The objects of `world` for which `query` holds seen by `viewer`; a ref naming an object
//! viewer means its body, as ref = viewer does. Errors: the viewer's
//! (ViewerFrameAt), a ref not in the model or gone (unknown_object), ref2 missing for between or
//! given for another relation, or equal to ref (bad_request).
QueryResult<RelationAnswer> Relate(const WorldView& world, const ViewerSpec& viewer, const RelationQuery& query);

}  // namespace simrip
