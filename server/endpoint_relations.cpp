// SimRip — GET /v1/relations: the request's viewer and relation parsed, the world at t asked
// for, the relation computed in the viewer's frame (query/relations.hpp), the answer encoded.
#include "server/endpoint_relations.hpp"

#include <array>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "query/relations.hpp"
#include "query/viewer.hpp"
#include "server/endpoint_support.hpp"
#include "server/viewer_params.hpp"

namespace simrip {
namespace {


QueryResult<RelationRef> ParseRef(const std::string& text) {
  if (text == "viewer") return RelationRef{};
  const QueryResult<ObjectId> id = ParseId(text);
  if (!id) return std::unexpected(id.error());
  return RelationRef{*id};
}

QueryResult<RelationQuery> ParseQuery(const QueryParams& params) {
  const std::string* relation = params.Find("relation");
  if (relation == nullptr) return std::unexpected(BadRequestError("relation is required: one of " + std::string(kRelationNames)));
  RelationQuery query;
  const std::optional<Relation> parsed = ParseRelation(*relation);
  if (!parsed) {
    return std::unexpected(
        BadRequestError("unknown relation '" + relation->substr(0, 40) + "'; relation is one of " + std::string(kRelationNames)));
  }
  query.relation = *parsed;
  if (const std::string* ref = params.Find("ref")) {
    const QueryResult<RelationRef> parsed_ref = ParseRef(*ref);
    if (!parsed_ref) return std::unexpected(parsed_ref.error());
    query.ref = *parsed_ref;
  }
  if (const std::string* ref2 = params.Find("ref2")) {
    const QueryResult<RelationRef> parsed_ref = ParseRef(*ref2);
    if (!parsed_ref) return std::unexpected(parsed_ref.error());
    query.ref2 = *parsed_ref;
  }
  return query;
}

//! An object the request names but the world at t lacks: the service tells unknown_object
//! (never in this episode) from not_yet_seen (it appears later).
std::optional<QueryError> Missing(const QueryService& service, const WorldView& world, std::optional<ObjectId> id) {
  if (!id) return std::nullopt;
  for (const ObjectView& object : world.objects) {
    if (object.id == *id) return std::nullopt;
  }
  const QueryResult<ObjectAtTime> asked = service.ObjectAt(*id, TimeSpec::At(world.t));
  if (!asked) return asked.error();
  return std::nullopt;
}

nlohmann::json Vector(const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

std::string RefName(const RelationRef& ref) { return ref.object ? FormatObjectId(*ref.object) : "viewer"; }

nlohmann::json AnswerJson(const WorldView& world, const ViewerSpec& viewer, const RelationQuery& query,
                          const RelationAnswer& answer) {
  nlohmann::json objects = nlohmann::json::array();
  for (const RelationHit& hit : answer.hits) {
    objects.push_back({{"id", FormatObjectId(hit.id)},
                       {"score", hit.score},
                       {"position_in_view", Vector(hit.p_VO)},
                       {"distance", hit.distance},
                       {"status", StatusName(hit.status)}});
  }
  nlohmann::json body{{"t", world.t},
                      {"tick", world.tick},
                      {"viewer", ViewerName(viewer)},
                      {"relation", RelationName(query.relation)},
                      {"ref", RefName(query.ref)},
                      {"frame",
                       {{"origin", Vector(answer.X_WV.translation())},
                        {"forward", Vector(answer.X_WV.linear().col(0))},
                        {"left", Vector(answer.X_WV.linear().col(1))}}},
                      {"dead_band", kDeadBand},
                      {"objects", std::move(objects)}};
  if (query.ref2) body["ref2"] = RefName(*query.ref2);
  return body;
}

}  // namespace

Response RelationsEndpoint(const QueryService& service, const QueryParams& params) {
  const QueryResult<TimeSpec> t = ParseTime(params, "t");
  if (!t) return ErrorResponse(t.error());
  const QueryResult<ViewerSpec> viewer = ParseViewerParams(params, true);
  if (!viewer) return ErrorResponse(viewer.error());
  const QueryResult<RelationQuery> query = ParseQuery(params);
  if (!query) return ErrorResponse(query.error());
  const QueryResult<WorldView> world = service.WorldAt(*t);
  if (!world) return ErrorResponse(world.error());
  const std::optional<ObjectId> viewer_object =
      viewer->kind == ViewerKind::kObject ? std::optional<ObjectId>(viewer->object) : std::nullopt;
  for (std::optional<ObjectId> id : {viewer_object, query->ref.object, query->ref2 ? query->ref2->object : std::nullopt}) {
    if (auto missing = Missing(service, *world, id)) return ErrorResponse(*missing);
  }
  const QueryResult<RelationAnswer> answer = Relate(*world, *viewer, *query);
  return Answer(answer, [&](const RelationAnswer& relations) { return AnswerJson(*world, *viewer, *query, relations); });
}

}  // namespace simrip
