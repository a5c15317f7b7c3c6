// SimRip — the inspector page's files, as compiled into the server from web/.
#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace simrip {

struct WebAsset {
  std::string_view name;          //!< e.g. "app.js"
  std::string_view content_type;  //!< e.g. "text/javascript; charset=utf-8"
  std::string_view body;
};

//! Every file of web/, by name.
std::span<const WebAsset> WebAssets();

//! The file named `name` (no folders), or nothing.
std::optional<WebAsset> FindWebAsset(std::string_view name);

}  // namespace simrip
