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

//! Which camera the parameters ask for: a named viewer, or a free eye and look.
QueryResult<ViewSpec> ParseView(const QueryParams& params) {
  ViewSpec view;
  const std::string* viewer = params.Find("viewer");
  const std::string* eye = params.Find("eye");
  const std::string* look = params.Find("look");
  if (eye != nullptr || look != nullptr) {
    if (viewer != nullptr) return std::unexpected(Bad("give either viewer or eye and look, not both"));
    if (eye == nullptr || look == nullptr) {
      return std::unexpected(Bad(std::string(eye == nullptr ? "eye" : "look") +
                                 " is missing: a free camera takes both, e.g. eye=0.8,0,0.5&look=0,0,0"));
    }
    auto eye_W = ParsePoint("eye", *eye);
    if (!eye_W) return std::unexpected(eye_W.error());
    auto look_W = ParsePoint("look", *look);
    if (!look_W) return std::unexpected(look_W.error());
    view.viewer = Viewer::kFree;
    view.eye_W = *eye_W;
    view.look_W = *look_W;
  } else if (viewer != nullptr) {
    const std::optional<Viewer> named = ParseViewer(*viewer);
    if (!named) {
      return std::unexpected(Bad("viewer '" + viewer->substr(0, 40) +
                                 "' is not one of robot, user, top; or give eye=x,y,z&look=x,y,z"));
    }
    view.viewer = *named;
  }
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
