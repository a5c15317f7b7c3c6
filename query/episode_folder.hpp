// SimRip — the files of a folder that may be episodes: what `simrip serve` and `simrip analyze`
// take from a folder they are given.
#pragma once

#include <expected>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace simrip {

struct EpisodeFolder {
  //! The folder's regular files in name order, without SQLite's sidecars (-wal, -shm,
  //! -journal beside their file, part of it) and without ground truth (*.truth.db).
  std::vector<std::filesystem::path> candidates;
  //! One SkippedNote for each ground-truth file left out.
  std::vector<std::string> notes;
};

//! Lists `folder`, not recursing. Fails with "FOLDER: cannot list the folder: why".
std::expected<EpisodeFolder, std::string> ListEpisodeFolder(const std::filesystem::path& folder);

//! "skipped FILE: why", the note for a file left out.
std::string SkippedNote(const std::filesystem::path& file, std::string_view why);

}  // namespace simrip
