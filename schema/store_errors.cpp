// SimRip — turning SQLite failures into the store's error codes and one-line messages.
#include "schema/store_errors.hpp"

namespace simrip {
namespace {

std::string_view Advice(StoreError::Code code) {
  switch (code) {
    case StoreError::Code::kDiskFull:
      return "free disk space (or raise the episode's size limit); earlier commits are intact";
    case StoreError::Code::kCorrupt:
      return "the file is damaged or truncated; restore it from a copy";
    case StoreError::Code::kNotAnEpisode:
      return "this is not a SimRip episode file";
    case StoreError::Code::kNotFound:
      return "check the path";
    default:
      return "check the disk and the file's permissions";
  }
}

}  // namespace

StoreError::Code CodeFor(int sqlite_code) {
  switch (sqlite_code & 0xff) {
    case SQLITE_FULL:
      return StoreError::Code::kDiskFull;
    case SQLITE_CORRUPT:
      return StoreError::Code::kCorrupt;
    case SQLITE_NOTADB:
      return StoreError::Code::kNotAnEpisode;
    case SQLITE_IOERR:
      // SQLite reads past a truncated end as a short read before it can call it corrupt.
      return sqlite_code == SQLITE_IOERR_SHORT_READ ? StoreError::Code::kCorrupt
                                                    : StoreError::Code::kIo;
    default:
      return StoreError::Code::kIo;
  }
}

StoreError ToStoreError(const SqliteError& error, const std::filesystem::path& path,
                        std::string_view doing) {
  const StoreError::Code code = CodeFor(error.code);
  std::string cause = error.what();
  const std::string generic = sqlite3_errstr(error.code);
  if (cause != generic) cause += " (" + generic + ")";
  return StoreError{code, path.string() + ": cannot " + std::string(doing) + ": " + cause + "; " +
                              std::string(Advice(code))};
}

}  // namespace simrip
