// SimRip — listing a folder's candidate episode files.
#include "query/episode_folder.hpp"

#include <algorithm>
#include <system_error>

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

}  // namespace

std::expected<EpisodeFolder, std::string> ListEpisodeFolder(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> files;
  std::error_code error;
  for (std::filesystem::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    std::error_code ignored;
    if (it->is_regular_file(ignored)) files.push_back(it->path());
  }
  if (error) {
    std::string message = folder.string();
    message += ": cannot list the folder: ";
    message += error.message();
    return std::unexpected(message);
  }
  std::sort(files.begin(), files.end());
  EpisodeFolder listed;
  for (const std::filesystem::path& file : files) {
    if (IsSidecar(file)) continue;
    if (file.filename().string().ends_with(".truth.db")) {
      listed.notes.push_back(SkippedNote(file, "ground truth beside a tabletop episode, not an episode"));
      continue;
    }
    listed.candidates.push_back(file);
  }
  return listed;
}

std::string SkippedNote(const std::filesystem::path& file, std::string_view why) {
  std::string note = "skipped ";
  note += file.string();
  note += ": ";
  note += why;
  return note;
}

}  // namespace simrip
