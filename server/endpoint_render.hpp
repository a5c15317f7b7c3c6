// SimRip — GET /v1/render: the mental model at t as a PNG, seen by the robot's head camera,
// the user's eyes, from above the table, or from any eye looking at any point.
#pragma once

#include "query/query_service.hpp"
#include "server/http_message.hpp"
#include "server/query_string.hpp"

namespace simrip {

//! Parameters t (default latest); the viewer as GET /v1/relations takes it: viewer=robot, user
//! or top (top when no viewer, eye or look is given), viewer=ID with look=x,y,z (from the
//! object's centre), or eye=x,y,z with look=x,y,z; width and height in pixels (default 320x240,
//! 16..1280 x 16..960). Answers image/png with headers X-SimRip-T and X-SimRip-Tick naming the
//! state drawn; errors as JSON.
Response RenderEndpoint(const QueryService& service, const QueryParams& params);

}  // namespace simrip
