// SimRip — POST /v1/simulate.
#include "server/endpoint_simulate.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "query/what_if.hpp"
#include "server/endpoint_support.hpp"
#include "server/json_views.hpp"

namespace simrip {
namespace {

using nlohmann::json;

constexpr std::string_view kExample =
    R"({"t":2.5,"horizon":3,"changes":[{"action":"push","object":"o1","velocity":[0.5,0,0]}]})";


//! Refuses the first key of `object` not in `allowed`, naming `where` it is ("the body", "changes[2]").
QueryResult<void> OnlyFields(const json& object, std::string_view where, std::span<const std::string_view> allowed) {
  const std::optional<std::string> unknown = UnknownField(object, allowed);
  if (!unknown) return {};
  return std::unexpected(BadRequestError(std::string(where) + " has an unknown field '" + unknown->substr(0, 40) +
                                         "'; it takes " + JoinedNames(allowed)));
}

QueryResult<Vec3> ParseVector(const json& change, std::string_view where, const char* field) {
  const auto it = change.find(field);
  const std::optional<Vec3> value = it == change.end() ? std::nullopt : JsonVec3(*it);
  if (!value) return std::unexpected(BadRequestError(std::string(where) + "." + field + " must be three numbers [x, y, z]"));
  return *value;
}

QueryResult<WorldChange> ParseChange(const json& change, std::size_t index) {
  const std::string where = "changes[" + std::to_string(index) + "]";
  if (!change.is_object()) return std::unexpected(BadRequestError(where + " must be an object with action and object"));
  const auto action = change.find("action");
  if (action == change.end() || !action->is_string()) {
    return std::unexpected(BadRequestError(where + ".action must be one of remove, move, push"));
  }
  const auto object = change.find("object");
  if (object == change.end() || !object->is_string()) {
    return std::unexpected(BadRequestError(where + ".object must be an object id such as \"o1\""));
  }
  WorldChange parsed;
  const QueryResult<ObjectId> id = ParseId(object->get<std::string>());
  if (!id) return std::unexpected(id.error());
  parsed.object = *id;
  const std::string& name = action->get_ref<const std::string&>();
  const char* value_field = nullptr;
  if (name == "remove") {
    parsed.action = WorldChange::Action::kRemove;
  } else if (name == "move") {
    parsed.action = WorldChange::Action::kMove;
    value_field = "position";
  } else if (name == "push") {
    parsed.action = WorldChange::Action::kPush;
    value_field = "velocity";
  } else {
    return std::unexpected(BadRequestError(where + ".action '" + name.substr(0, 40) + "' is not one of remove, move, push"));
  }
  std::vector<std::string_view> fields = {"action", "object"};
  if (value_field != nullptr) fields.push_back(value_field);
  if (auto only = OnlyFields(change, where, fields); !only) return std::unexpected(only.error());
  if (value_field != nullptr) {
    auto value = ParseVector(change, where, value_field);
    if (!value) return std::unexpected(value.error());
    parsed.value = *value;
  }
  return parsed;
}

//! A number field of the body; `fallback` when absent, or an error naming the field when required.
QueryResult<double> NumberField(const json& body, const char* field, std::optional<double> fallback) {
  const auto it = body.find(field);
  if (it == body.end()) {
    if (fallback) return *fallback;
    return std::unexpected(BadRequestError(std::string(field) + " is required: seconds to simulate past t, e.g. " +
                               std::string(kExample)));
  }
  if (!it->is_number()) return std::unexpected(BadRequestError(std::string(field) + " must be a number of seconds"));
  return it->get<double>();
}

struct SimulateBody {
  TimeSpec t = TimeSpec::Latest();
  WhatIf what_if;
};

QueryResult<SimulateBody> ParseBody(const std::string& text) {
  json body;
  try {
    body = json::parse(text);
  } catch (const json::exception& error) {
    return std::unexpected(BadRequestError(std::string("the body is not JSON (") + error.what() + "); send e.g. " +
                               std::string(kExample)));
  }
  if (!body.is_object()) return std::unexpected(BadRequestError("the body must be a JSON object such as " + std::string(kExample)));
  static constexpr std::array<std::string_view, 4> kFields = {"t", "horizon", "step", "changes"};
  if (auto only = OnlyFields(body, "the body", kFields); !only) return std::unexpected(only.error());
  SimulateBody parsed;
  if (const auto t = body.find("t"); t != body.end()) {
    if (t->is_number()) {
      parsed.t = TimeSpec::At(t->get<double>());
    } else if (!(t->is_string() && t->get_ref<const std::string&>() == "latest")) {
      return std::unexpected(BadRequestError("t must be a number of seconds or \"latest\""));
    }
  }
  const QueryResult<double> horizon = NumberField(body, "horizon", std::nullopt);
  if (!horizon) return std::unexpected(horizon.error());
  const QueryResult<double> step = NumberField(body, "step", kDefaultWhatIfStep);
  if (!step) return std::unexpected(step.error());
  parsed.what_if.horizon = *horizon;
  parsed.what_if.step = *step;
  if (const auto changes = body.find("changes"); changes != body.end()) {
    if (!changes->is_array()) return std::unexpected(BadRequestError("changes must be an array of changes"));
    // Counted before parsing, so a huge list is refused without building it.
    if (changes->size() > kMaxWhatIfChanges) {
      return std::unexpected(BadRequestError(std::to_string(changes->size()) + " changes is more than the limit of " +
                                 std::to_string(kMaxWhatIfChanges)));
    }
    for (std::size_t i = 0; i < changes->size(); ++i) {
      auto change = ParseChange((*changes)[i], i);
      if (!change) return std::unexpected(change.error());
      parsed.what_if.changes.push_back(*change);
    }
  }
  return parsed;
}

json PredictionJson(const Prediction& prediction) {
  json tracks = json::array();
  for (const PredictedTrack& track : prediction.tracks) {
    json samples = json::array();
    for (const PredictedSample& sample : track.samples) {
      samples.push_back({{"t", sample.t},
                         {"tick", sample.tick},
                         {"position", sample.position},
                         {"velocity", sample.velocity},
                         {"status", StatusName(sample.status)}});
    }
    tracks.push_back({{"id", FormatObjectId(track.id)}, {"samples", std::move(samples)}});
  }
  json events = json::array();
  for (const EventAtTime& event : prediction.events) events.push_back(EventJson(event.t, event.event));
  return {{"t", prediction.t},
          {"tick", prediction.tick},
          {"horizon", prediction.horizon},
          {"step", prediction.step},
          {"tracks", std::move(tracks)},
          {"events", std::move(events)}};
}

}  // namespace

Response SimulateEndpoint(const Request& request, const QueryService& service) {
  const QueryResult<SimulateBody> body = ParseBody(request.body);
  if (!body) return ErrorResponse(body.error());
  const QueryResult<StateAtTime> start = service.StateAt(body->t);
  if (!start) return ErrorResponse(start.error());
  return Answer(PredictWhatIf(*start, service.Model(), body->what_if), PredictionJson);
}

}  // namespace simrip
