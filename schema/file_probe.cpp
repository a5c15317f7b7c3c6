// SimRip — what a file's first bytes and size say before SQLite is asked to open it.
#include "schema/file_probe.hpp"

#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

namespace simrip {
namespace {

// The database header, https://www.sqlite.org/fileformat.html#the_database_header
constexpr std::size_t kHeaderSize = 100;
constexpr char kMagic[] = "SQLite format 3";  // 16 bytes with its terminating NUL

std::uint32_t BigEndian(const std::uint8_t* bytes, int size) {
  std::uint32_t value = 0;
  for (int i = 0; i < size; ++i) value = (value << 8) | bytes[i];
  return value;
}

StoreError Error(StoreError::Code code, const std::filesystem::path& path, const std::string& why) {
  return StoreError{code, path.string() + ": " + why};
}

}  // namespace

std::optional<StoreError> ProbeEpisodeFile(const std::filesystem::path& path) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (status.type() == std::filesystem::file_type::not_found) {
    return Error(StoreError::Code::kNotFound, path, "no such episode file; check the path");
  }
  if (error) {
    return Error(StoreError::Code::kIo, path, "cannot stat: " + error.message());
  }
  if (!std::filesystem::is_regular_file(status)) {
    return Error(StoreError::Code::kNotAnEpisode, path, "not a regular file");
  }
  const auto size = std::filesystem::file_size(path, error);
  if (error) return Error(StoreError::Code::kIo, path, "cannot stat: " + error.message());
  if (size == 0) {
    return Error(StoreError::Code::kNotAnEpisode, path, "empty file, not a SimRip episode");
  }

  std::array<std::uint8_t, kHeaderSize> header{};
  std::ifstream in(path, std::ios::binary);
  in.read(reinterpret_cast<char*>(header.data()), header.size());
  if (!in && !in.eof()) return Error(StoreError::Code::kIo, path, "cannot read the file");
  const auto got = static_cast<std::size_t>(in.gcount());
  const std::size_t magic_size = sizeof(kMagic);
  if (got < magic_size || std::memcmp(header.data(), kMagic, magic_size) != 0) {
    return Error(StoreError::Code::kNotAnEpisode, path, "not an SQLite file, so not an episode");
  }
  if (got < kHeaderSize) {
    return Error(StoreError::Code::kCorrupt, path,
                 "truncated: " + std::to_string(size) + " bytes, shorter than the SQLite header");
  }

  const std::uint32_t raw_page_size = BigEndian(&header[16], 2);
  const std::uint64_t page_size = raw_page_size == 1 ? 65536 : raw_page_size;
  if (page_size < 512 || (page_size & (page_size - 1)) != 0) {
    return Error(StoreError::Code::kCorrupt, path,
                 "damaged header: page size " + std::to_string(page_size));
  }
  if (size % page_size != 0) {
    return Error(StoreError::Code::kCorrupt, path,
                 "truncated: " + std::to_string(size) + " bytes is not a whole number of " +
                     std::to_string(page_size) + "-byte pages; restore it from a copy");
  }

  // The header's page count is trustworthy only when the last writer kept it up to date, and
  // it describes the file only once any -wal beside it has been checkpointed.
  const std::uint32_t change_counter = BigEndian(&header[24], 4);
  const std::uint64_t page_count = BigEndian(&header[28], 4);
  const std::uint32_t valid_for = BigEndian(&header[92], 4);
  std::filesystem::path wal = path;
  wal += "-wal";
  const auto wal_size = std::filesystem::file_size(wal, error);
  const bool wal_has_frames = !error && wal_size > 0;
  if (page_count > 0 && valid_for == change_counter && !wal_has_frames &&
      size < page_count * page_size) {
    return Error(StoreError::Code::kCorrupt, path,
                 "truncated: " + std::to_string(size) + " bytes, but its header says " +
                     std::to_string(page_count) + " pages of " + std::to_string(page_size) +
                     " bytes (" + std::to_string(page_count * page_size) +
                     "); restore it from a copy");
  }
  return std::nullopt;
}

}  // namespace simrip
