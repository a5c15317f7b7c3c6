// SimRip — one SQLite connection, owned, and the error SQLite reports inside the store.
#include "database/database.hpp"

#include "database/statement.hpp"

namespace simrip {
namespace {

// Another process may hold the file a moment (a recorder and servers share it: WAL recovery,
// a checkpoint, a reader opening it as it is made): long enough to ride that out, short enough
// to report a stuck file.
constexpr int kBusyTimeoutMs = 5000;

}  // namespace

SqliteError::SqliteError(int code, const std::string& message)
    : std::runtime_error(message), code(code) {}

Database::Database(const std::filesystem::path& path, int flags) {
  sqlite3* db = nullptr;
  const int rc = sqlite3_open_v2(path.c_str(), &db, flags | SQLITE_OPEN_EXRESCODE, nullptr);
  db_.reset(db);  // sqlite3_open_v2 hands back a handle even on failure; it must be closed
  if (rc != SQLITE_OK) {
    if (db == nullptr) throw SqliteError(rc, sqlite3_errstr(rc));
    Fail(rc);
  }
  sqlite3_busy_timeout(db, kBusyTimeoutMs);
}

void Database::Exec(const char* sql) {
  char* message = nullptr;
  const int rc = sqlite3_exec(db_.get(), sql, nullptr, nullptr, &message);
  if (rc == SQLITE_OK) return;
  const std::string text = message != nullptr ? message : sqlite3_errstr(rc);
  sqlite3_free(message);
  throw SqliteError(sqlite3_extended_errcode(db_.get()), text);
}

std::string Database::Pragma(const std::string& name) {
  Statement statement(*this, "PRAGMA " + name, Statement::kOnce);
  auto cursor = statement.Query();
  return cursor.Next() ? cursor.Text(0) : std::string();
}

void Database::SetPragma(const std::string& name, std::int64_t value) {
  Statement statement(*this, "PRAGMA " + name + " = " + std::to_string(value), Statement::kOnce);
  auto cursor = statement.Query();
  while (cursor.Next()) {
  }
}

void Database::Fail(int rc) const {
  throw SqliteError(rc, sqlite3_errmsg(db_.get()));
}

}  // namespace simrip
