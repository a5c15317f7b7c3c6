// SimRip — the episode files a batch runs over: the files named, and the files of the folders
// named, in path order.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace simrip {

struct EpisodeFile {
  std::filesystem::path path;
  //! Found in a folder rather than named: a file there that is not an episode is passed over
  //! with a note, as `simrip serve` does, instead of failing.
  bool from_folder = false;
};

struct EpisodeFileList {
  std::vector<EpisodeFile> files;  //!< sorted by path, each path once
  std::vector<std::string> notes;  //!< "skipped FILE: why" for ground truth left out of folders
  std::vector<std::string> failures;  //!< "skipped FOLDER: why" for folders that cannot be listed
};

//! Expands `paths` (files, or folders of them, not recursing). In folders, SQLite's sidecars
//! (-wal, -shm, -journal beside their file) are left out silently and ground truth (*.truth.db)
//! with a note. A folder that cannot be listed is a failure; any other path, missing ones
//! included, is a named file: whether it is an episode is found when it is opened.
EpisodeFileList ListEpisodeFiles(std::span<const std::filesystem::path> paths);

}  // namespace simrip
