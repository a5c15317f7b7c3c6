// SimRip — query lines: each kind's fields, their types, and the request they make.
#include "analysis/query_line.hpp"

#include <algorithm>
#include <optional>
#include <span>

#include <nlohmann/json.hpp>

#include "analysis/request_target.hpp"
#include "query/relations.hpp"
#include "world/event.hpp"

namespace simrip {
namespace {

using nlohmann::json;

enum class FieldType {
  kText,       //!< any string: an object id, a viewer, a ref
  kTime,       //!< seconds or "latest"
  kSeconds,    //!< a number
  kVec3,       //!< [x, y, z]
  kRelation,   //!< one of kRelationNames
  kEventType,  //!< one of EventTypeNames()
  kChanges,    //!< simulate's list of changes
};

struct FieldSpec {
  std::string_view name;
  FieldType type;
  bool required;
};

constexpr FieldSpec kObjectFields[] = {{"object", FieldType::kText, true}, {"t", FieldType::kTime, false}};
constexpr FieldSpec kWorldFields[] = {{"t", FieldType::kTime, false}};
constexpr FieldSpec kTrackFields[] = {{"object", FieldType::kText, true},
                                      {"from", FieldType::kTime, false},
                                      {"to", FieldType::kTime, false},
                                      {"step", FieldType::kSeconds, false}};
constexpr FieldSpec kRelationsFields[] = {{"t", FieldType::kTime, false},       {"viewer", FieldType::kText, false},
                                          {"relation", FieldType::kRelation, true}, {"ref", FieldType::kText, false},
                                          {"ref2", FieldType::kText, false},    {"eye", FieldType::kVec3, false},
                                          {"look", FieldType::kVec3, false}};
constexpr FieldSpec kEventsFields[] = {{"from", FieldType::kTime, false},
                                       {"to", FieldType::kTime, false},
                                       {"type", FieldType::kEventType, false},
                                       {"object", FieldType::kText, false}};
constexpr FieldSpec kSimulateFields[] = {{"t", FieldType::kTime, false},
                                         {"horizon", FieldType::kSeconds, true},
                                         {"step", FieldType::kSeconds, false},
                                         {"changes", FieldType::kChanges, false}};

std::span<const FieldSpec> FieldsOf(QueryKind kind) {
  switch (kind) {
    case QueryKind::kObject: return kObjectFields;
    case QueryKind::kWorld: return kWorldFields;
    case QueryKind::kTrack: return kTrackFields;
    case QueryKind::kRelations: return kRelationsFields;
    case QueryKind::kEvents: return kEventsFields;
    case QueryKind::kSimulate: return kSimulateFields;
  }
  return kWorldFields;
}

std::string KindList() {
  std::string list;
  for (const QueryKind kind : kQueryKinds) {
    if (!list.empty()) list += ", ";
    list += QueryKindName(kind);
  }
  return list;
}

std::string FieldList(QueryKind kind) {
  std::string list;
  for (const FieldSpec& field : FieldsOf(kind)) {
    list += field.name;
    list += ", ";
  }
  list += "name";
  return list;
}

std::string Quoted(std::string_view text) {
  std::string quoted = "\"";
  quoted += text;
  quoted += '"';
  return quoted;
}

bool IsVec3(const json& value) {
  return value.is_array() && value.size() == 3 &&
         std::all_of(value.begin(), value.end(), [](const json& item) { return item.is_number(); });
}

//! Why `change` is not one of simulate's changes, or nullopt when it is; the server checks the
//! rest (object ids, the fields each action takes).
std::optional<std::string> ChangeProblem(const json& change) {
  if (!change.is_object()) return "is not an object";
  const auto action = change.find("action");
  if (action == change.end() || !action->is_string()) return "needs \"action\": remove, move or push";
  const std::string& name = action->get_ref<const std::string&>();
  if (name != "remove" && name != "move" && name != "push") return "has an action that is not remove, move or push";
  const auto object = change.find("object");
  if (object == change.end() || !object->is_string()) return "needs \"object\", an object id such as \"o1\"";
  for (const char* vector : {"position", "velocity"}) {
    const auto it = change.find(vector);
    if (it != change.end() && !IsVec3(*it)) {
      std::string problem = "has a ";
      problem += vector;
      problem += " that is not three numbers [x, y, z]";
      return problem;
    }
  }
  return std::nullopt;
}

//! Why `value` does not fit `field`, or nullopt when it does.
std::optional<std::string> TypeProblem(const FieldSpec& field, const json& value) {
  std::string problem = Quoted(field.name);
  switch (field.type) {
    case FieldType::kText:
      if (value.is_string()) return std::nullopt;
      problem += " must be a string";
      return problem;
    case FieldType::kTime:
      if (value.is_number() || (value.is_string() && value.get_ref<const std::string&>() == "latest")) return std::nullopt;
      problem += " must be a number of seconds or \"latest\"";
      return problem;
    case FieldType::kSeconds:
      if (value.is_number()) return std::nullopt;
      problem += " must be a number of seconds";
      return problem;
    case FieldType::kVec3:
      if (IsVec3(value)) return std::nullopt;
      problem += " must be three numbers [x, y, z]";
      return problem;
    case FieldType::kRelation:
      if (value.is_string() && ParseRelation(value.get_ref<const std::string&>())) return std::nullopt;
      problem += " must be one of ";
      problem += kRelationNames;
      return problem;
    case FieldType::kEventType:
      if (value.is_string() && ParseEventType(value.get_ref<const std::string&>())) return std::nullopt;
      problem += " must be an event type: ";
      for (const std::string_view name : EventTypeNames()) {
        problem += name;
        problem += name == EventTypeNames().back() ? "" : ", ";
      }
      return problem;
    case FieldType::kChanges:
      if (!value.is_array()) {
        problem += " must be an array of changes such as {\"action\":\"push\",\"object\":\"o1\",\"velocity\":[0.3,0,0]}";
        return problem;
      }
      for (std::size_t i = 0; i < value.size(); ++i) {
        if (auto change = ChangeProblem(value[i])) {
          problem += " item ";
          problem += std::to_string(i);
          problem += ' ';
          problem += *change;
          return problem;
        }
      }
      return std::nullopt;
  }
  return std::nullopt;
}

//! The request a checked line stands for: the path of its endpoint with the other fields as
//! parameters, or simulate's body.
Request RequestFor(QueryKind kind, const json& line) {
  Request request{"GET", "", "", "", ""};
  if (kind == QueryKind::kSimulate) {
    json body = json::object();
    for (const FieldSpec& field : kSimulateFields) {
      if (const auto it = line.find(field.name); it != line.end()) body[std::string(field.name)] = *it;
    }
    request.method = "POST";
    request.target = "/v1/simulate";
    request.body = body.dump();
    request.content_type = "application/json";
    return request;
  }
  const bool object_in_path = kind == QueryKind::kObject || kind == QueryKind::kTrack;
  switch (kind) {
    case QueryKind::kWorld: request.target = "/v1/world"; break;
    case QueryKind::kRelations: request.target = "/v1/relations"; break;
    case QueryKind::kEvents: request.target = "/v1/events"; break;
    default:
      request.target = "/v1/objects/";
      request.target += PercentEncode(line.at("object").get<std::string>());
      if (kind == QueryKind::kTrack) request.target += "/track";
  }
  for (const FieldSpec& field : FieldsOf(kind)) {
    if (object_in_path && field.name == "object") continue;
    if (const auto it = line.find(field.name); it != line.end()) AppendParameter(request.target, field.name, *it);
  }
  return request;
}

}  // namespace

std::expected<AnalysisQuery, std::string> ParseQueryLine(std::string_view text, int line) {
  const json parsed = json::parse(text, nullptr, false);
  if (parsed.is_discarded()) return std::unexpected("not JSON: give one JSON object per line");
  if (!parsed.is_object()) {
    return std::unexpected("not a JSON object: give e.g. {\"query\":\"object\",\"object\":\"o1\",\"t\":2.5}");
  }
  const auto query = parsed.find("query");
  if (query == parsed.end() || !query->is_string()) {
    return std::unexpected("\"query\" is required, a string: one of " + KindList());
  }
  const std::string& kind_name = query->get_ref<const std::string&>();
  const auto* kind = std::find_if(std::begin(kQueryKinds), std::end(kQueryKinds),
                                  [&](QueryKind candidate) { return QueryKindName(candidate) == kind_name; });
  if (kind == std::end(kQueryKinds)) {
    std::string message = "unknown query ";
    message += Quoted(kind_name.substr(0, 40));
    message += "; \"query\" is one of ";
    message += KindList();
    return std::unexpected(message);
  }
  const std::span<const FieldSpec> fields = FieldsOf(*kind);
  AnalysisQuery result;
  result.kind = *kind;
  result.line = line;
  for (const auto& [key, value] : parsed.items()) {
    if (key == "query") continue;
    if (key == "name") {
      if (!value.is_string()) return std::unexpected("\"name\" must be a string");
      result.name = value.get<std::string>();
      continue;
    }
    const auto field = std::find_if(fields.begin(), fields.end(), [&](const FieldSpec& spec) { return spec.name == key; });
    if (field == fields.end()) {
      std::string message = "unknown field ";
      message += Quoted(key.substr(0, 40));
      message += " for a ";
      message += kind_name;
      message += " query; it takes ";
      message += FieldList(*kind);
      return std::unexpected(message);
    }
    if (auto problem = TypeProblem(*field, value)) return std::unexpected(*problem);
  }
  for (const FieldSpec& field : fields) {
    if (field.required && !parsed.contains(field.name)) {
      std::string message = Quoted(field.name);
      message += " is required for a ";
      message += kind_name;
      message += " query";
      return std::unexpected(message);
    }
  }
  result.request = RequestFor(*kind, parsed);
  return result;
}

}  // namespace simrip
