// SimRip — turning SQLite failures into the store's error codes and one-line messages.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "database/database.hpp"
#include "schema/episode_store.hpp"

namespace simrip {

//! The StoreError code for an SQLite extended result code met while working on an episode.
StoreError::Code CodeFor(int sqlite_code);

//! "<path>: cannot <doing>: <SQLite's message>; <what to do>", with the code from CodeFor.
StoreError ToStoreError(const SqliteError& error, const std::filesystem::path& path,
                        std::string_view doing);

}  // namespace simrip
