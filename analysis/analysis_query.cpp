// SimRip — the names of the query kinds.
#include "analysis/analysis_query.hpp"

namespace simrip {

std::string_view QueryKindName(QueryKind kind) {
  switch (kind) {
    case QueryKind::kObject: return "object";
    case QueryKind::kWorld: return "world";
    case QueryKind::kTrack: return "track";
    case QueryKind::kRelations: return "relations";
    case QueryKind::kEvents: return "events";
    case QueryKind::kSimulate: return "simulate";
  }
  return "world";
}

}  // namespace simrip
