// SimRip — one JSON query line, checked field by field and turned into its API request.
#pragma once

#include <expected>
#include <string>
#include <string_view>

#include "analysis/analysis_query.hpp"

namespace simrip {

//! Parses one line of a query file (a JSON object with "query", the kind's fields and an
//! optional "name"). Fails with a one-line reason naming the field: not JSON, not an object,
//! unknown kind, unknown or missing field, wrong type. `line` is recorded in the query.
std::expected<AnalysisQuery, std::string> ParseQueryLine(std::string_view text, int line);

}  // namespace simrip
