// SimRip — GET /v1/render.
#include "server/endpoint_render.hpp"

#include <array>
#include <climits>
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "query/mental_drawing.hpp"
#include "server/endpoint_support.hpp"
#include "server/viewer_params.hpp"

namespace simrip {
namespace {


//! A whole number of pixels; the bounds are the renderer's to check and report.
QueryResult<int> ParsePixels(const QueryParams& params, std::string_view name, int fallback) {
  const std::string* text = params.Find(name);
  if (text == nullptr) return fallback;
  const QueryResult<double> value = ParseDecimal(name, *text);
  if (!value) return std::unexpected(value.error());
  if (*value != std::floor(*value) || *value < INT_MIN || *value > INT_MAX) {
    return std::unexpected(BadRequestError(std::string(name) + "=" + text->substr(0, 40) + " is not a whole number of pixels"));
  }
  return static_cast<int>(*value);
}

QueryResult<ViewSpec> ParseView(const QueryParams& params) {
  ViewSpec view;
  auto viewer = ParseViewerParams(params, false);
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
