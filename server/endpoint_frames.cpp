// SimRip — POST /v1/frames.
#include "server/endpoint_frames.hpp"

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

#include "server/endpoint_support.hpp"
#include "server/json_views.hpp"

namespace simrip {
namespace {

//! "image/png" or "image/jpeg" from a Content-Type such as "Image/PNG; q=1"; "" for others.
std::string MediaTypeOf(std::string_view content_type) {
  std::string type(content_type.substr(0, content_type.find(';')));
  while (!type.empty() && std::isspace(static_cast<unsigned char>(type.back()))) type.pop_back();
  std::transform(type.begin(), type.end(), type.begin(), [](unsigned char c) { return std::tolower(c); });
  return type == "image/png" || type == "image/jpeg" ? type : "";
}

//! A comma-separated list of decimals: "0.1,-0.2,3e-1".
QueryResult<std::vector<double>> ParseList(std::string_view name, std::string_view text) {
  std::vector<double> values;
  while (true) {
    const std::size_t comma = text.find(',');
    const QueryResult<double> value = ParseDecimal(name, text.substr(0, comma));
    if (!value) return std::unexpected(value.error());
    values.push_back(*value);
    if (values.size() > 64) {
      return std::unexpected(QueryError{QueryError::Code::kBadRequest, std::string(name) + " has too many values"});
    }
    if (comma == std::string_view::npos) return values;
    text.remove_prefix(comma + 1);
  }
}

}  // namespace

std::optional<Response> AdmitFrame(const Request& request, const HandlerOptions& options) {
  FrameSink& sink = *options.frames;
  if (!HasToken(request, options.token)) {
    sink.CountRejected("unauthorized");
    return Unauthorized("POST /v1/frames");
  }
  if (MediaTypeOf(request.content_type).empty()) {
    sink.CountRejected("media_type");
    return ErrorResponse(415, "unsupported_media_type",
                         "Content-Type '" + request.content_type.substr(0, 40) +
                             "' is not an image this server decodes; send image/png or image/jpeg");
  }
  return std::nullopt;
}

Response FramesEndpoint(const Request& request, const QueryParams& params, const HandlerOptions& options) {
  FrameSink& sink = *options.frames;
  const auto fail = [&](Response response) {
    sink.CountRejected("bad_parameter");
    return response;
  };
  const std::string* t = params.Find("t");
  const std::string* joints = params.Find("joints");
  if (t == nullptr || joints == nullptr) {
    return fail(BadRequest(std::string(t == nullptr ? "t" : "joints") +
                           " is required: POST /v1/frames?t=SECONDS&joints=a,b,c,d,e,f,g"));
  }
  FrameUpload upload;
  const QueryResult<double> time = ParseDecimal("t", *t);
  if (!time) return fail(ErrorResponse(time.error()));
  upload.t = *time;
  auto angles = ParseList("joints", *joints);
  if (!angles) return fail(ErrorResponse(angles.error()));
  upload.joints = std::move(*angles);
  if (const std::string* forces = params.Find("forces")) {
    auto values = ParseList("forces", *forces);
    if (!values) return fail(ErrorResponse(values.error()));
    upload.forces = std::move(*values);
  }
  if (const std::string* gripper = params.Find("gripper")) {
    const QueryResult<double> value = ParseDecimal("gripper", *gripper);
    if (!value) return fail(ErrorResponse(value.error()));
    upload.gripper = *value;
  }
  const std::string media_type = MediaTypeOf(request.content_type);
  upload.media_type = media_type;
  upload.body = request.body;
  const auto accepted = sink.Accept(upload);
  if (!accepted) return ErrorResponse(accepted.error().status, accepted.error().code, accepted.error().message);
  return JsonResponse(200, FrameAcceptedJson(*accepted));
}

}  // namespace simrip
