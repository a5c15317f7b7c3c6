// SimRip — one query of a batch analysis: its kind, its label and the API request that answers it.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "server/http_message.hpp"

namespace simrip {

//! What a query line asks, each the counterpart of one endpoint of the API (server/openapi.json).
enum class QueryKind {
  kObject,     //!< GET /v1/objects/{id}?t=
  kWorld,      //!< GET /v1/world?t=
  kTrack,      //!< GET /v1/objects/{id}/track?from=&to=&step=
  kRelations,  //!< GET /v1/relations?t=&viewer=&relation=&ref=...
  kEvents,     //!< GET /v1/events?from=&to=&type=&object=
  kSimulate,   //!< POST /v1/simulate
};

//! Every kind, in the order CSV columns come in.
inline constexpr QueryKind kQueryKinds[] = {QueryKind::kObject,    QueryKind::kWorld,  QueryKind::kTrack,
                                            QueryKind::kRelations, QueryKind::kEvents, QueryKind::kSimulate};

//! The kind's name in query lines and CSV columns: "object", "world", "track", ...
std::string_view QueryKindName(QueryKind kind);

//! A validated query line, ready to be answered over any episode.
struct AnalysisQuery {
  QueryKind kind = QueryKind::kWorld;
  std::optional<std::string> name;  //!< the line's "name", its label in the output
  int line = 0;                     //!< where it stands in the query file, from 1
  Request request;                  //!< exactly what a client would send the server
};

}  // namespace simrip
