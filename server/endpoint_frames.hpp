// SimRip — POST /v1/frames: a real robot's frame (the image as the body, its time and joint
// readings as parameters) handed to the server's frame sink (simrip ingest --serve).
#pragma once

#include <optional>

#include "server/handler.hpp"
#include "server/http_message.hpp"
#include "server/query_string.hpp"

namespace simrip {

//! What comes before the parameters are checked: the token (401) and an image Content-Type
//! (415), each refusal counted by the sink. Needs options.frames.
std::optional<Response> AdmitFrame(const Request& request, const HandlerOptions& options);

//! `t` and `joints` required, `forces` and `gripper` optional; the sink's answer or refusal.
Response FramesEndpoint(const Request& request, const QueryParams& params, const HandlerOptions& options);

}  // namespace simrip
