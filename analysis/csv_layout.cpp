// SimRip — the CSV columns of each kind of answer and the flattening of answers into rows.
#include "analysis/csv_layout.hpp"

#include <algorithm>
#include <cctype>
#include <initializer_list>
#include <string_view>
#include <utility>

namespace simrip {
namespace {

using nlohmann::ordered_json;

//! An array of the answer that makes rows: its path of nested arrays ({"tracks", "samples"}:
//! one row per sample of each track) and the fields its rows fill, as paths from the answer.
struct RowSource {
  std::vector<std::string> arrays;
  std::vector<std::string> fields;
};

struct Layout {
  std::vector<std::string> scalars;  //!< paths filled alike in every row of an answer
  std::vector<RowSource> rows;
};

//! Which element each row array stands at in one row: ("tracks.samples", 3).
using Binding = std::vector<std::pair<std::string, std::size_t>>;

//! {prefix.0, prefix.1, ...}.
void AddVector(std::vector<std::string>& fields, const std::string& prefix, int size) {
  for (int i = 0; i < size; ++i) {
    std::string field = prefix;
    field += '.';
    field += std::to_string(i);
    fields.push_back(std::move(field));
  }
}

//! `names` under `prefix` ("" for the answer itself), a name "position#3" standing for
//! position.0..2.
std::vector<std::string> Paths(const std::string& prefix, std::initializer_list<std::string_view> names) {
  std::vector<std::string> fields;
  for (const std::string_view name : names) {
    std::string path = prefix.empty() ? "" : prefix + ".";
    const std::size_t hash = name.find('#');
    path += name.substr(0, hash);
    if (hash == std::string_view::npos) {
      fields.push_back(std::move(path));
    } else {
      AddVector(fields, path, std::stoi(std::string(name.substr(hash + 1))));
    }
  }
  return fields;
}

std::vector<std::string> ObjectPaths(const std::string& prefix) {
  return Paths(prefix, {"id", "shape", "color.name", "color.rgb#3", "size.radius", "size.x", "size.y", "size.z", "mass",
                        "position#3", "velocity#3", "status", "last_seen", "weight.value", "weight.category"});
}

std::vector<std::string> EventPaths(const std::string& prefix) {
  return Paths(prefix, {"t", "tick", "type", "object", "other"});
}

std::vector<std::string> Joined(std::vector<std::string> first, const std::vector<std::string>& second) {
  first.insert(first.end(), second.begin(), second.end());
  return first;
}

Layout LayoutOf(QueryKind kind) {
  switch (kind) {
    case QueryKind::kObject: return {Joined(Paths("", {"t", "tick"}), ObjectPaths("")), {}};
    case QueryKind::kWorld:
      return {Paths("", {"t", "tick", "robot.joints#7", "robot.forces#7", "robot.gripper", "robot.head_pose.position#3",
                         "robot.head_pose.quaternion#4", "robot.holding", "user.head#3"}),
              {{{"objects"}, ObjectPaths("objects")}}};
    case QueryKind::kTrack:
      return {Paths("", {"id"}), {{{"samples"}, Paths("samples", {"t", "tick", "position#3", "status"})}}};
    case QueryKind::kRelations:
      return {Paths("", {"t", "tick", "viewer", "relation", "ref", "ref2", "frame.origin#3", "frame.forward#3",
                         "frame.left#3", "dead_band"}),
              {{{"objects"}, Paths("objects", {"id", "score", "position_in_view#3", "distance", "status"})}}};
    case QueryKind::kEvents: return {{}, {{{"events"}, EventPaths("events")}}};
    case QueryKind::kSimulate:
      return {Paths("", {"t", "tick", "horizon", "step"}),
              {{{"tracks", "samples"},
                Joined(Paths("tracks", {"id"}),
                       Paths("tracks.samples", {"t", "tick", "position#3", "velocity#3", "status"}))},
               {{"events"}, EventPaths("events")}}};
  }
  return {};
}

bool IsIndex(std::string_view token) {
  return !token.empty() && std::all_of(token.begin(), token.end(), [](unsigned char c) { return std::isdigit(c); });
}

//! The value at `path` in `body`, the arrays of the row taken at their bound element; null
//! where there is none.
ordered_json ValueAt(const ordered_json& body, std::string_view path, const Binding& binding) {
  const ordered_json* node = &body;
  std::string arrays;  // the names walked so far, as the binding names row arrays
  while (!path.empty()) {
    const std::size_t dot = path.find('.');
    const std::string_view token = path.substr(0, dot);
    path = dot == std::string_view::npos ? std::string_view() : path.substr(dot + 1);
    if (node->is_array() && !IsIndex(token)) {
      const auto bound = std::find_if(binding.begin(), binding.end(), [&](const auto& b) { return b.first == arrays; });
      if (bound == binding.end() || bound->second >= node->size()) return nullptr;
      node = &(*node)[bound->second];
    }
    if (node->is_array()) {
      if (!IsIndex(token)) return nullptr;
      const std::size_t index = std::stoul(std::string(token));
      if (index >= node->size()) return nullptr;
      node = &(*node)[index];
      continue;
    }
    if (!node->is_object()) return nullptr;
    const auto found = node->find(token);
    if (found == node->end()) return nullptr;
    node = &*found;
    if (!arrays.empty()) arrays += '.';
    arrays += token;
  }
  return *node;
}

//! Every binding of the nested `arrays` under `node`, from `depth` on, in order: element 0 of
//! the first array with each element of the next, and so on; `prefix` names the arrays above.
void Bindings(const ordered_json& node, const std::vector<std::string>& arrays, std::size_t depth,
              std::string prefix, Binding& binding, std::vector<Binding>& out) {
  if (depth == arrays.size()) {
    out.push_back(binding);
    return;
  }
  if (!node.is_object()) return;
  const auto found = node.find(arrays[depth]);
  if (found == node.end() || !found->is_array()) return;
  if (!prefix.empty()) prefix += '.';
  prefix += arrays[depth];
  for (std::size_t i = 0; i < found->size(); ++i) {
    binding.emplace_back(prefix, i);
    Bindings((*found)[i], arrays, depth + 1, prefix, binding, out);
    binding.pop_back();
  }
}

std::vector<std::string> Cells(const ordered_json& body, const Layout& layout, const Binding& binding) {
  std::vector<std::string> cells;
  for (const std::string& column : ErrorColumns()) cells.push_back(CellText(ValueAt(body, column, binding)));
  for (const std::string& path : layout.scalars) cells.push_back(CellText(ValueAt(body, path, binding)));
  for (const RowSource& source : layout.rows) {
    for (const std::string& path : source.fields) cells.push_back(CellText(ValueAt(body, path, binding)));
  }
  return cells;
}

}  // namespace

const std::vector<std::string>& ErrorColumns() {
  static const std::vector<std::string> kColumns = {"error.code", "error.message"};
  return kColumns;
}

std::vector<std::string> KindColumns(QueryKind kind) {
  const Layout layout = LayoutOf(kind);
  std::vector<std::string> columns;
  const auto add = [&](const std::string& path) {
    std::string column(QueryKindName(kind));
    column += '.';
    column += path;
    columns.push_back(std::move(column));
  };
  for (const std::string& path : layout.scalars) add(path);
  for (const RowSource& source : layout.rows) {
    for (const std::string& path : source.fields) add(path);
  }
  return columns;
}

std::vector<FlatRow> FlattenAnswer(QueryKind kind, const ordered_json& body) {
  const Layout layout = LayoutOf(kind);
  std::vector<FlatRow> rows;
  if (!body.contains("error")) {
    for (const RowSource& source : layout.rows) {
      std::vector<Binding> bindings;
      Binding binding;
      Bindings(body, source.arrays, 0, "", binding, bindings);
      for (const Binding& bound : bindings) rows.push_back(FlatRow{rows.size(), Cells(body, layout, bound)});
    }
  }
  if (rows.empty()) rows.push_back(FlatRow{std::nullopt, Cells(body, layout, {})});
  return rows;
}

std::string CellText(const ordered_json& value) {
  if (value.is_null()) return "";
  if (value.is_string()) return value.get<std::string>();
  return value.dump();
}

}  // namespace simrip
