// SimRip — how each kind of answer becomes CSV rows: a fixed set of dotted columns per kind,
// and one row per element of the answer's arrays of samples, events or objects.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/analysis_query.hpp"

namespace simrip {

//! The columns every answer fills when it is an error: {"error.code", "error.message"}.
const std::vector<std::string>& ErrorColumns();

//! The kind's own columns, named "KIND.PATH" where PATH walks the answer with array elements
//! by index ("object.position.0") and the element of the row's array by its array's name
//! ("track.samples.t"). Fixed per kind, whatever an answer holds.
std::vector<std::string> KindColumns(QueryKind kind);

//! One CSV row of an answer: `index` numbers the rows of one answer from 0, and is absent when
//! the answer has no elements to make rows of (an error, no events); `cells` follow
//! ErrorColumns() then KindColumns(kind), empty where the answer has no such value.
struct FlatRow {
  std::optional<std::size_t> index;
  std::vector<std::string> cells;
};

//! The rows of `body`, an answer to a `kind` query: one per element of the kind's row arrays
//! (a track's samples; a world's objects; a relation's objects; events; a prediction's samples
//! of every track, then its events), each with the answer's other fields repeated; a single
//! row without index when there are none.
std::vector<FlatRow> FlattenAnswer(QueryKind kind, const nlohmann::ordered_json& body);

//! A JSON value as a cell: strings as they are, numbers in their shortest round-trip form,
//! true/false, null as empty, anything else as compact JSON.
std::string CellText(const nlohmann::ordered_json& value);

}  // namespace simrip
