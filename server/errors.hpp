// SimRip — errors at the HTTP boundary: QueryError codes to statuses, and the JSON error body.
#pragma once

#include <string_view>

#include "query/query_service.hpp"
#include "server/http_message.hpp"

namespace simrip {

//! The HTTP status a query error becomes (errors are converted once, here: docs/ARCHITECTURE.md, section 5).
int HttpStatus(QueryError::Code code);

//! The API's name for a query error: "bad_request", "unknown_object", ...
std::string_view ErrorCodeName(QueryError::Code code);

//! A response whose body is {"error":{"code":code,"message":message}}.
Response ErrorResponse(int status, std::string_view code, std::string_view message);

//! ErrorResponse for a query error, with its mapped status and code name.
Response ErrorResponse(const QueryError& error);

}  // namespace simrip
