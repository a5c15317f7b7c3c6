// SimRip — expanding the command line's files and folders into episode files.
#include "analysis/episode_files.hpp"

#include <algorithm>
#include <tuple>

#include "query/episode_folder.hpp"

namespace simrip {
namespace {

void AddFolder(const std::filesystem::path& folder, EpisodeFileList& list) {
  auto listed = ListEpisodeFolder(folder);
  if (!listed) {
    std::string failure = "skipped ";
    failure += listed.error();
    list.failures.push_back(std::move(failure));
    return;
  }
  list.notes.insert(list.notes.end(), listed->notes.begin(), listed->notes.end());
  for (std::filesystem::path& file : listed->candidates) list.files.push_back(EpisodeFile{std::move(file), true});
}

}  // namespace

EpisodeFileList ListEpisodeFiles(std::span<const std::filesystem::path> paths) {
  EpisodeFileList list;
  for (const std::filesystem::path& path : paths) {
    std::error_code error;
    // A path that is missing or cannot be looked at is kept as a named file: opening it fails
    // with the store's reason, and it counts among the failed episodes.
    if (std::filesystem::is_directory(path, error)) {
      AddFolder(path, list);
    } else {
      list.files.push_back(EpisodeFile{path, false});
    }
  }
  std::sort(list.files.begin(), list.files.end(),
            [](const EpisodeFile& a, const EpisodeFile& b) {
              return std::tie(a.path, a.from_folder) < std::tie(b.path, b.from_folder);
            });
  // A file both named and found in a named folder is answered once, as the named file.
  list.files.erase(std::unique(list.files.begin(), list.files.end(),
                               [](const EpisodeFile& a, const EpisodeFile& b) { return a.path == b.path; }),
                   list.files.end());
  std::sort(list.notes.begin(), list.notes.end());
  return list;
}

}  // namespace simrip
