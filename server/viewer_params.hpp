// SimRip — the viewer a request names, as /v1/relations and /v1/render both take it: a named
// viewer (user, robot, top), an object with the point it faces, or a free eye and look point.
#pragma once

#include <string_view>

#include <Eigen/Core>

#include "query/query_service.hpp"
#include "query/viewer.hpp"
#include "server/query_string.hpp"

namespace simrip {

//! The viewers a message lists as allowed.
inline constexpr std::string_view kViewerChoices =
    "user, robot, top, an object id with look=x,y,z, or eye=x,y,z&look=x,y,z";

//! "x,y,z": exactly three finite decimals, metres in W; the parameter `name` is named in errors.
QueryResult<Eigen::Vector3d> ParsePoint(std::string_view name, std::string_view text);

//! The viewer of `viewer`, `eye` and `look`. With none given: a bad_request when `required`,
//! else the top viewer. A malformed object id is unknown_object; whether it exists is the
//! caller's to ask.
QueryResult<ViewerSpec> ParseViewerParams(const QueryParams& params, bool required);

}  // namespace simrip
