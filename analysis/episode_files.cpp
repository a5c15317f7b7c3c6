// SimRip — expanding the command line's files and folders into episode files.
#include "analysis/episode_files.hpp"

#include <algorithm>
#include <string_view>
#include <system_error>
#include <tuple>

namespace simrip {
namespace {

// What SQLite keeps beside a live or interrupted episode: part of that file, not one of its own.
constexpr std::string_view kSidecarSuffixes[] = {"-wal", "-shm", "-journal"};

bool IsSidecar(const std::filesystem::path& file) {
  const std::string name = file.string();
  return std::any_of(std::begin(kSidecarSuffixes), std::end(kSidecarSuffixes), [&](std::string_view suffix) {
    std::error_code ignored;
    return name.ends_with(suffix) && std::filesystem::exists(name.substr(0, name.size() - suffix.size()), ignored);
  });
}

std::string Skipped(const std::filesystem::path& path, std::string_view why) {
  std::string line = "skipped ";
  line += path.string();
  line += ": ";
  line += why;
  return line;
}

void AddFolder(const std::filesystem::path& folder, EpisodeFileList& list) {
  std::error_code error;
  for (std::filesystem::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    std::error_code ignored;
    if (!it->is_regular_file(ignored) || IsSidecar(it->path())) continue;
    if (it->path().filename().string().ends_with(".truth.db")) {
      list.notes.push_back(Skipped(it->path(), "ground truth beside a tabletop episode, not an episode"));
      continue;
    }
    list.files.push_back(EpisodeFile{it->path(), true});
  }
  if (error) {
    std::string why = "cannot list the folder: ";
    why += error.message();
    list.failures.push_back(Skipped(folder, why));
  }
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
