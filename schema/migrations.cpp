// SimRip — the schema's versions: the embedded SQL migrations and how a file is brought up to date.
#include "schema/migrations.hpp"

#include <string>

#include "schema/store_errors.hpp"

namespace simrip {

int SupportedVersion() { return Migrations().back().version; }

std::optional<StoreError> CheckVersion(const std::filesystem::path& path,
                                       std::int64_t file_version) {
  if (file_version <= SupportedVersion()) return std::nullopt;
  return StoreError{StoreError::Code::kNewerVersion,
                    path.string() + ": schema version " + std::to_string(file_version) +
                        " was written by a newer SimRip; this build supports versions up to " +
                        std::to_string(SupportedVersion()) + "; open it with a newer SimRip"};
}

std::expected<void, StoreError> Migrate(Database& db, const std::filesystem::path& path) {
  std::int64_t version = 0;
  try {
    version = std::stoll(db.Pragma("user_version"));
  } catch (const SqliteError& error) {
    return std::unexpected(ToStoreError(error, path, "read the schema version"));
  }
  if (auto newer = CheckVersion(path, version)) return std::unexpected(*newer);

  for (const Migration& migration : Migrations()) {
    if (migration.version <= version) continue;
    try {
      db.Exec("BEGIN IMMEDIATE");
      db.Exec(std::string(migration.sql).c_str());
      db.SetPragma("user_version", migration.version);
      db.Exec("COMMIT");
    } catch (const SqliteError& error) {
      if (sqlite3_get_autocommit(db.get()) == 0) sqlite3_exec(db.get(), "ROLLBACK", nullptr, nullptr, nullptr);
      return std::unexpected(
          ToStoreError(error, path, "apply schema migration " + std::string(migration.name)));
    }
  }
  return {};
}

}  // namespace simrip
