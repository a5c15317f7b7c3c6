// SimRip — the OpenAPI 3 document served at /v1/openapi.json.
#pragma once

#include <string_view>

namespace simrip {

//! server/openapi.json as it was at build time (embedded by CMake, so the binary stands alone).
std::string_view OpenApiDocument();

}  // namespace simrip
