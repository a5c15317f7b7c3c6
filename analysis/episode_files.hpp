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
  std::vector<std::string> failures;  //!< "skipped PATH: why" for paths missing or unreadable
};

//! Expands `paths` (files, or folders of them, not recursing). In folders, SQLite's sidecars
//! (-wal, -shm, -journal beside their file) are left out silently and ground truth (*.truth.db)
//! with a note. A path that does not exist or a folder that cannot be listed is a failure;
//! whether a file is an episode is only found when it is opened.
EpisodeFileList ListEpisodeFiles(std::span<const std::filesystem::path> paths);

}  // namespace simrip
