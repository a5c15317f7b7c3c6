// SimRip — a prepared SQLite statement with bound parameters, and a cursor over its rows.
#pragma once

#include <sqlite3.h>

#include <concepts>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "database/database.hpp"

namespace simrip {

//! Reads the rows of one execution; resets the statement when it goes away, so no read
//! transaction outlives the query (a reader would otherwise never see later commits).
class Cursor {
 public:
  explicit Cursor(sqlite3_stmt* statement) : statement_(statement) {}
  Cursor(const Cursor&) = delete;
  Cursor& operator=(const Cursor&) = delete;
  ~Cursor() { sqlite3_reset(statement_); }

  //! Steps to the next row; false when there is none. Throws SqliteError.
  bool Next();

  bool IsNull(int column) const { return sqlite3_column_type(statement_, column) == SQLITE_NULL; }
  std::int64_t Int(int column) const { return sqlite3_column_int64(statement_, column); }
  double Real(int column) const { return sqlite3_column_double(statement_, column); }
  std::string Text(int column) const;
  //! Valid until the next Next() or the cursor's end.
  std::span<const std::uint8_t> Blob(int column) const;

 private:
  sqlite3_stmt* statement_;
};

//! Prepared once with sqlite3_prepare_v3; values always go in as bound parameters ?1..?N.
class Statement {
 public:
  enum Lifetime { kOnce, kPersistent };  //!< kPersistent: SQLITE_PREPARE_PERSISTENT, kept for reuse

  Statement(Database& db, std::string_view sql, Lifetime lifetime = kPersistent);
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  ~Statement() { sqlite3_finalize(statement_); }

  //! Binds `args` to ?1..?N, steps to the end and resets: INSERT, UPDATE, BEGIN, COMMIT.
  //! Text and blobs are bound without copying; they are only read during this call.
  template <typename... Args>
  void Run(const Args&... args) {
    BindAll(SQLITE_STATIC, args...);
    Cursor cursor(statement_);
    while (cursor.Next()) {
    }
  }

  //! Binds copies of `args` to ?1..?N and returns a cursor over the rows.
  template <typename... Args>
  Cursor Query(const Args&... args) {
    BindAll(SQLITE_TRANSIENT, args...);
    return Cursor(statement_);
  }

 private:
  template <typename... Args>
  void BindAll([[maybe_unused]] sqlite3_destructor_type lifetime, const Args&... args) {
    sqlite3_clear_bindings(statement_);
    [[maybe_unused]] int index = 0;
    (Bind(++index, args, lifetime), ...);
  }

  void Bind(int index, std::integral auto value, sqlite3_destructor_type) {
    Check(sqlite3_bind_int64(statement_, index, static_cast<std::int64_t>(value)));
  }
  void Bind(int index, double value, sqlite3_destructor_type);
  void Bind(int index, std::string_view text, sqlite3_destructor_type lifetime);
  void Bind(int index, const std::string& text, sqlite3_destructor_type lifetime) {
    Bind(index, std::string_view(text), lifetime);
  }
  void Bind(int index, std::span<const std::uint8_t> blob, sqlite3_destructor_type lifetime);
  void Bind(int index, const std::vector<std::uint8_t>& blob, sqlite3_destructor_type lifetime) {
    Bind(index, std::span<const std::uint8_t>(blob), lifetime);
  }
  void Bind(int index, std::nullopt_t, sqlite3_destructor_type);
  template <typename T>
  void Bind(int index, const std::optional<T>& value, sqlite3_destructor_type lifetime) {
    if (value) {
      Bind(index, *value, lifetime);
    } else {
      Bind(index, std::nullopt, lifetime);
    }
  }
  void Check(int rc) const;

  sqlite3_stmt* statement_ = nullptr;
};

}  // namespace simrip
