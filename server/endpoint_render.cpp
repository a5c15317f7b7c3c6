// SimRip — GET /v1/render.
#include "server/endpoint_render.hpp"

#include <array>
#include <climits>
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "query/mental_scene.hpp"
#include "server/endpoint_support.hpp"

namespace simrip {
namespace {

QueryError Bad(std::string message) { return {QueryError::Code::kBadRequest, std::move(message)}; }

//! A whole number of pixels; the bounds are the renderer's to check and report.
QueryResult<int> ParsePixels(const QueryParams& params, std::string_view name, int fallback) {
  const std::string* text = params.Find(name);
  if (text == nullptr) return fallback;
  const QueryResult<double> value = ParseDecimal(name, *text);
  if (!value) return std::unexpected(value.error());
  if (*value != std::floor(*value) || *value < INT_MIN || *value > INT_MAX) {
    return std::unexpected(Bad(std::string(name) + "=" + text->substr(0, 40) + " is not a whole number of pixels"));
  }
  return static_cast<int>(*value);
}

//! "x,y,z": exactly three finite decimals, metres in W.
QueryResult<Eigen::Vector3d> ParsePoint(std::string_view name, std::string_view text) {
  Eigen::Vector3d point;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = text.find(',');
    if ((i < 2) == (comma == std::string_view::npos)) {
      return std::unexpected(Bad(std::string(name) + "=" + std::string(text.substr(0, 40)) +
                                 " is not a point; give three numbers x,y,z in metres, e.g. " + std::string(name) +
                                 "=0.8,0,0.5"));
    }
    const QueryResult<double> value = ParseDecimal(name, text.substr(0, comma));
    if (!value) return std::unexpected(value.error());
    point[i] = *value;
    text.remove_prefix(i < 2 ? comma + 1 : text.size());
  }
  return point;
}

constexpr std::string_view kViewers =
    "robot, user, top, an object id with look=x,y,z, or no viewer and eye=x,y,z&look=x,y,z";

//! Which viewer the parameters name, as GET /v1/relations takes them: a named viewer, a free
//! eye with its look point, or an object with its look point; top when none is given.
QueryResult<ViewerSpec> ParseViewerParams(const QueryParams& params) {
  const std::string* name = params.Find("viewer");
  const std::string* eye = params.Find("eye");
  const std::string* look = params.Find("look");
  ViewerSpec viewer;
  if (eye != nullptr) {
    if (name != nullptr) return std::unexpected(Bad("give either viewer or eye and look, not both"));
    if (look == nullptr) return std::unexpected(Bad("look is missing: a free camera takes both, e.g. eye=0.8,0,0.5&look=0,0,0"));
    auto eye_W = ParsePoint("eye", *eye);
    if (!eye_W) return std::unexpected(eye_W.error());
    viewer.kind = ViewerKind::kEye;
    viewer.eye_W = *eye_W;
  } else if (name == nullptr) {
    if (look != nullptr) return std::unexpected(Bad("eye is missing: look is for eye=x,y,z or an object viewer"));
    return viewer;
  } else if (const std::optional<ViewerKind> kind = ParseViewerName(*name)) {
    if (look != nullptr) return std::unexpected(Bad("look is only for eye=x,y,z or an object viewer, not viewer=" + *name));
    viewer.kind = *kind;
    return viewer;
  } else if (const std::optional<ObjectId> id = ParseObjectId(*name); id && FormatObjectId(*id) == *name) {
    if (look == nullptr) {
      return std::unexpected(Bad("viewer=" + *name + " needs look=x,y,z, the point the object faces"));
    }
    viewer.kind = ViewerKind::kObject;
    viewer.object = *id;
  } else {
    return std::unexpected(Bad("viewer '" + name->substr(0, 40) + "' is not one of " + std::string(kViewers)));
  }
  auto look_W = ParsePoint("look", *look);
  if (!look_W) return std::unexpected(look_W.error());
  viewer.look_W = *look_W;
  return viewer;
}

QueryResult<ViewSpec> ParseView(const QueryParams& params) {
  ViewSpec view;
  auto viewer = ParseViewerParams(params);
  if (!viewer) return std::unexpected(viewer.error());
  view.viewer = *viewer;
  auto width = ParsePixels(params, "width", view.width);
  if (!width) return std::unexpected(width.error());
  auto height = ParsePixels(params, "height", view.height);
  if (!height) return std::unexpected(height.error());
  view.width = *width;
  view.height = *height;
  return view;
}

}  // namespace

Response RenderEndpoint(const QueryService& service, const QueryParams& params) {
  static constexpr std::array<std::string_view, 6> kAllowed = {"t", "viewer", "width", "height", "eye", "look"};
  if (auto refused = CheckParams(params, "GET /v1/render", kAllowed)) return *refused;
  const QueryResult<TimeSpec> t = ParseTime(params, "t");
  if (!t) return ErrorResponse(t.error());
  const QueryResult<ViewSpec> view = ParseView(params);
  if (!view) return ErrorResponse(view.error());
  const QueryResult<StateAtTime> state = service.StateAt(*t);
  if (!state) return ErrorResponse(state.error());
  const QueryResult<std::vector<unsigned char>> png = RenderViewPng(state->state, service.Model(), *view);
  if (!png) return ErrorResponse(png.error());
  Response response;
  response.content_type = "image/png";
  response.body.assign(png->begin(), png->end());
  // A PNG has no place for the state's time, so the headers carry what JSON answers do.
  response.headers.emplace_back("X-SimRip-T", nlohmann::json(state->t).dump());
  response.headers.emplace_back("X-SimRip-Tick", std::to_string(state->tick));
  return response;
}

}  // namespace simrip
