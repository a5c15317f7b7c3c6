// SimRip — the schema's versions: the embedded SQL migrations and how a file is brought up to date.
#pragma once

#include <cstdint>
#include <expected>
#include <filesystem>
#include <optional>
#include <span>
#include <string_view>

#include "database/database.hpp"
#include "schema/episode_store.hpp"

namespace simrip {

//! PRAGMA application_id of every episode ('SRIP'); sql/001_initial.sql sets it.
inline constexpr std::int32_t kApplicationId = 0x53524950;

//! One schema step: applying `sql` to a file at version - 1 brings it to `version`.
struct Migration {
  int version;
  std::string_view name;  //!< the file under schema/sql/, e.g. "001_initial.sql"
  std::string_view sql;
};

//! Every migration, in version order, as embedded at build time from schema/sql/.
std::span<const Migration> Migrations();

//! The newest schema version this build writes and reads.
int SupportedVersion();

//! kNewerVersion, naming the file and both versions, when `file_version` is beyond this build.
std::optional<StoreError> CheckVersion(const std::filesystem::path& path, std::int64_t file_version);

//! Applies each migration newer than the file's PRAGMA user_version, each in its own
//! transaction together with the new user_version, so a failure leaves the last good version.
std::expected<void, StoreError> Migrate(Database& db, const std::filesystem::path& path);

}  // namespace simrip
