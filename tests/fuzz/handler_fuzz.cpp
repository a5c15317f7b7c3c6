// SimRip — libFuzzer target over the pure request handler: arbitrary bytes become a request's
// method, target, headers and body, so the router, the query-string and number parsing, and
// the JSON bodies of the write endpoints all see hostile input; the target's query string also
// goes to the live stream's parameter parser, which the session calls before the handler.
// Answering anything is fine; crashing, a sanitizer report or a response that breaks the API's
// shape is the finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "server/handler.hpp"
#include "server/live_options.hpp"
#include "tests/server/fake_query_service.hpp"

namespace {

using namespace simrip;

//! Takes every frame whose fields parse, so the handler's /v1/frames path runs to its end.
class AcceptingFrameSink : public FrameSink {
 public:
  std::expected<FrameAccepted, FrameRefusal> Accept(const FrameUpload& frame) override {
    return FrameAccepted{frame.t, 1, frame.t, 2};
  }
  void CountRejected(std::string_view) override {}
  IngestTally Tally() const override { return {}; }
};

//! The next field of `rest`, up to a '\n' (consumed) or the end.
std::string TakeLine(std::string_view& rest) {
  const std::size_t end = rest.find('\n');
  std::string line(rest.substr(0, end));
  rest = end == std::string_view::npos ? std::string_view{} : rest.substr(end + 1);
  return line;
}

//! {"error":{"code":STRING,"message":STRING}}, the shape of every error (server/openapi.json).
bool IsErrorBody(std::string_view text) {
  const nlohmann::json body = nlohmann::json::parse(text, nullptr, false);
  if (!body.is_object() || !body.contains("error")) return false;
  const nlohmann::json& error = body["error"];
  return error.is_object() && error.contains("code") && error["code"].is_string() &&
         error.contains("message") && error["message"].is_string();
}

}  // namespace

//! Input: one byte of options (bit 0: the server has a bearer token; bit 1: it takes frames),
//! then method, target, Content-Type and Authorization, one per line, then the body.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::string_view rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  AcceptingFrameSink frames;
  HandlerOptions options;
  if (data[0] & 1) options.token = "fuzz-token";
  if (data[0] & 2) options.frames = &frames;
  Request request;
  request.method = TakeLine(rest);
  request.target = TakeLine(rest);
  request.content_type = TakeLine(rest);
  request.authorization = TakeLine(rest);
  request.body = std::string(rest);
  const std::string_view target = request.target;
  const std::string_view query =
      target.find('?') == std::string_view::npos ? "" : target.substr(target.find('?') + 1);
  const auto live = ParseLiveOptions(query, ParamsOf(*ApiEndpoints().Match("/v1/live")->endpoint));
  if (live && !(live->rate >= kLiveMinRate && live->rate <= kLiveMaxRate)) std::abort();
  // A fresh service per input: the fake logs its calls, and one input must not see another's.
  const simrip::testing::FakeQueryService service;
  const Response response = Handle(request, service, options);
  // The API's promises that hold whatever was asked.
  if (response.status < 200 || response.status > 599) std::abort();
  if (response.status >= 400 && !IsErrorBody(response.body)) std::abort();
  return 0;
}
