// SimRip — what a file's first bytes and size say before SQLite is asked to open it.
#pragma once

#include <filesystem>
#include <optional>

#include "schema/episode_store.hpp"

namespace simrip {

//! The error Open must report without involving SQLite: a missing file, a directory, a file
//! that is not SQLite, or one shorter than its own header says (truncated). Nothing if the
//! file looks whole; SQLite then checks the rest.
std::optional<StoreError> ProbeEpisodeFile(const std::filesystem::path& path);

}  // namespace simrip
