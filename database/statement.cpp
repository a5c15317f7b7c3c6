// SimRip — a prepared SQLite statement with bound parameters, and a cursor over its rows.
#include "database/statement.hpp"

namespace simrip {

bool Cursor::Next() {
  const int rc = sqlite3_step(statement_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  throw SqliteError(rc, sqlite3_errmsg(sqlite3_db_handle(statement_)));
}

std::string Cursor::Text(int column) const {
  const auto* text = sqlite3_column_text(statement_, column);
  const int size = sqlite3_column_bytes(statement_, column);
  return text != nullptr ? std::string(reinterpret_cast<const char*>(text), size) : std::string();
}

std::span<const std::uint8_t> Cursor::Blob(int column) const {
  const auto* data = static_cast<const std::uint8_t*>(sqlite3_column_blob(statement_, column));
  const int size = sqlite3_column_bytes(statement_, column);
  return data != nullptr ? std::span(data, static_cast<std::size_t>(size))
                         : std::span<const std::uint8_t>();
}

Statement::Statement(Database& db, std::string_view sql, Lifetime lifetime) {
  const unsigned flags = lifetime == kPersistent ? SQLITE_PREPARE_PERSISTENT : 0;
  const int rc = sqlite3_prepare_v3(db.get(), sql.data(), static_cast<int>(sql.size()), flags,
                                    &statement_, nullptr);
  if (rc != SQLITE_OK) db.Fail(rc);
}

void Statement::Bind(int index, double value, sqlite3_destructor_type) {
  Check(sqlite3_bind_double(statement_, index, value));
}

void Statement::Bind(int index, std::string_view text, sqlite3_destructor_type lifetime) {
  Check(sqlite3_bind_text64(statement_, index, text.data(), text.size(), lifetime, SQLITE_UTF8));
}

void Statement::Bind(int index, std::span<const std::uint8_t> blob,
                     sqlite3_destructor_type lifetime) {
  // A zero-length blob still needs a non-null pointer, or SQLite binds NULL.
  static constexpr std::uint8_t kEmpty = 0;
  Check(sqlite3_bind_blob64(statement_, index, blob.empty() ? &kEmpty : blob.data(), blob.size(),
                            lifetime));
}

void Statement::Bind(int index, std::nullopt_t, sqlite3_destructor_type) {
  Check(sqlite3_bind_null(statement_, index));
}

void Statement::Check(int rc) const {
  if (rc != SQLITE_OK) throw SqliteError(rc, sqlite3_errmsg(sqlite3_db_handle(statement_)));
}

}  // namespace simrip
