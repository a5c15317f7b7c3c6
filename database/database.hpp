// SimRip — one SQLite connection, owned, and the error SQLite reports inside the store.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

namespace simrip {

//! A failed SQLite call. Internal to schema/: the writer and reader convert it to StoreError
//! or StoreFailure at their public boundary.
struct SqliteError : std::runtime_error {
  SqliteError(int code, const std::string& message);
  int code;  //!< the extended result code, e.g. SQLITE_IOERR_SHORT_READ
};

class Database {
 public:
  //! sqlite3_open_v2 with `flags` plus extended result codes, waiting up to 5 s for a file
  //! another connection holds locked; throws SqliteError.
  Database(const std::filesystem::path& path, int flags);

  sqlite3* get() const { return db_.get(); }
  //! Runs SQL without parameters or results (a migration script, a PRAGMA); throws SqliteError.
  void Exec(const char* sql);
  //! Runs "PRAGMA name" and returns its first column as text ("" when it returns no row).
  std::string Pragma(const std::string& name);
  //! Sets an integer PRAGMA. PRAGMAs take no bound parameters, so the value is formatted in;
  //! it is always an integer, never text from outside.
  void SetPragma(const std::string& name, std::int64_t value);
  //! Throws SqliteError for `rc` with the connection's current message.
  [[noreturn]] void Fail(int rc) const;

 private:
  struct Close {
    void operator()(sqlite3* db) const { sqlite3_close_v2(db); }
  };
  std::unique_ptr<sqlite3, Close> db_;
};

}  // namespace simrip
