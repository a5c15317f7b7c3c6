// SimRip — EpisodeLibrary: the episodes of some files and folders, probed at open, queried lazily.
#include "query/episode_library.hpp"

#include <algorithm>
#include <chrono>
#include <system_error>
#include <unordered_map>
#include <utility>

#include "query/episode_clock.hpp"
#include "query/episode_folder.hpp"

namespace simrip {
namespace {

// How many ids an unknown-episode message suggests.
constexpr std::size_t kSuggestedIds = 5;

//! A StoreError's message already starts with the file's name.
std::string Skipped(const StoreError& error) {
  std::string note = "skipped ";
  note += error.message;
  return note;
}

std::string Quoted(std::string_view text) {
  std::string quoted = "'";
  quoted += text;
  quoted += "'";
  return quoted;
}

EpisodeInfo InfoOf(const EpisodeSummary& summary) {
  const std::chrono::nanoseconds dt(summary.dt_ns);
  EpisodeInfo info;
  info.id = summary.episode_id;
  info.scenario = summary.scenario;
  info.seed = summary.seed;
  info.started_at = summary.started_at;
  info.dt = std::chrono::duration<double>(dt).count();
  info.latest_tick = summary.latest_tick;
  info.t_latest = EpisodeClock(dt).SecondsOf(summary.latest_tick);
  info.object_count = static_cast<std::size_t>(summary.object_count);
  info.size_bytes = summary.size_bytes;
  info.scene_file = summary.scene_file;
  info.finished = summary.finished;
  return info;
}

//! A file failing under the library is the server's fault, not the request's.
QueryError FileFailed(std::string_view doing, std::string_view id, const StoreError& error) {
  std::string message = "cannot ";
  message += doing;
  message += " episode ";
  message += Quoted(id);
  message += ": ";
  message += error.message;
  return QueryError{QueryError::Code::kInternal, std::move(message)};
}

}  // namespace

std::expected<std::unique_ptr<EpisodeLibrary>, std::string> EpisodeLibrary::Open(
    std::span<const std::filesystem::path> paths, LibraryOptions options) {
  std::vector<Shelved> episodes;
  std::vector<std::string> notes;
  std::unordered_map<std::string, std::filesystem::path> first_file_of;
  const auto shelve = [&](const std::filesystem::path& file, EpisodeSummary summary) {
    const auto [first, fresh] = first_file_of.try_emplace(summary.episode_id, file);
    if (!fresh) {
      std::string why = "episode ";
      why += Quoted(summary.episode_id);
      why += " is already in the library from ";
      why += first->second.string();
      notes.push_back(SkippedNote(file, why));
      return;
    }
    std::string id = summary.episode_id;
    episodes.push_back(Shelved{file, std::move(id), std::move(summary), nullptr});
  };

  for (const std::filesystem::path& path : paths) {
    std::error_code error;
    const auto status = std::filesystem::status(path, error);
    if (status.type() == std::filesystem::file_type::not_found) {
      return std::unexpected(path.string() + ": no such episode file or folder; check the path");
    }
    if (error) return std::unexpected(path.string() + ": cannot stat: " + error.message());
    if (!std::filesystem::is_directory(status)) {
      auto summary = SummarizeEpisode(path);
      if (!summary) return std::unexpected(summary.error().message);
      shelve(path, std::move(*summary));
      continue;
    }
    auto folder = ListEpisodeFolder(path);
    if (!folder) return std::unexpected(folder.error());
    notes.insert(notes.end(), folder->notes.begin(), folder->notes.end());
    for (const std::filesystem::path& file : folder->candidates) {
      auto summary = SummarizeEpisode(file);
      if (!summary) {
        notes.push_back(Skipped(summary.error()));
        continue;
      }
      shelve(file, std::move(*summary));
    }
  }

  if (episodes.empty()) {
    std::string message = "no SimRip episodes in";
    for (const std::filesystem::path& path : paths) {
      message += ' ';
      message += path.string();
    }
    if (!notes.empty()) {
      message += " (";
      message += std::to_string(notes.size());
      message += " files skipped, e.g. ";
      message += notes.front();
      message += ")";
    }
    return std::unexpected(message);
  }
  std::sort(episodes.begin(), episodes.end(),
            [](const Shelved& a, const Shelved& b) { return a.id < b.id; });
  return std::unique_ptr<EpisodeLibrary>(new EpisodeLibrary(std::move(episodes), std::move(notes), options));
}

EpisodeLibrary::EpisodeLibrary(std::vector<Shelved> episodes, std::vector<std::string> notes, LibraryOptions options)
    : episodes_(std::move(episodes)), notes_(std::move(notes)), options_(options) {
  options_.max_open = std::max<std::size_t>(options_.max_open, 1);
  // Ordered by id, so among equal start times the later one wins the tie with the larger id.
  for (std::size_t i = 1; i < episodes_.size(); ++i) {
    if (episodes_[i].summary.started_at >= episodes_[default_].summary.started_at) default_ = i;
  }
}

std::size_t EpisodeLibrary::IndexOf(std::string_view id) const {
  if (id.empty()) return default_;
  const auto found = std::lower_bound(episodes_.begin(), episodes_.end(), id,
                                      [](const Shelved& episode, std::string_view key) { return episode.id < key; });
  if (found == episodes_.end() || found->id != id) return episodes_.size();
  return static_cast<std::size_t>(found - episodes_.begin());
}

QueryError EpisodeLibrary::UnknownEpisode(std::string_view id) const {
  std::string message = "no episode ";
  message += Quoted(id.substr(0, 80));
  message += " here; it has ";
  const std::size_t shown = std::min(episodes_.size(), kSuggestedIds);
  for (std::size_t i = 0; i < shown; ++i) {
    if (i > 0) message += ", ";
    message += Quoted(episodes_[i].id);
  }
  if (episodes_.size() > shown) {
    message += " and ";
    message += std::to_string(episodes_.size() - shown);
    message += " more";
  }
  message += " (GET /v1/episodes lists them all)";
  return QueryError{QueryError::Code::kUnknownEpisode, std::move(message)};
}

std::vector<std::shared_ptr<const EpisodeQueries>> EpisodeLibrary::Touch(std::size_t index) const {
  const auto found = std::find(recent_.begin(), recent_.end(), index);
  if (found != recent_.end()) recent_.erase(found);
  recent_.push_back(index);
  std::vector<std::shared_ptr<const EpisodeQueries>> closing;
  while (recent_.size() > options_.max_open) {
    closing.push_back(std::move(episodes_[recent_.front()].queries));
    recent_.erase(recent_.begin());
  }
  return closing;
}

QueryResult<std::shared_ptr<const QueryService>> EpisodeLibrary::Find(std::string_view id) const {
  const std::size_t index = IndexOf(id);
  if (index == episodes_.size()) return std::unexpected(UnknownEpisode(id));
  const Shelved& episode = episodes_[index];
  // Services closed here end (files closed) only once the lock is released.
  std::vector<std::shared_ptr<const EpisodeQueries>> closing;
  {
    std::lock_guard lock(mutex_);
    if (episode.queries) {
      closing = Touch(index);
      return episode.queries;
    }
  }
  // Opened without the lock, so the other episodes answer meanwhile.
  auto opened = EpisodeQueries::Open(episode.path);
  if (!opened) return std::unexpected(FileFailed("open", episode.id, opened.error()));
  std::shared_ptr<const EpisodeQueries> queries = std::move(*opened);
  std::lock_guard lock(mutex_);
  // Another thread may have opened it too: everyone keeps using the first.
  if (episode.queries) {
    closing.push_back(std::exchange(queries, episode.queries));
  } else {
    episode.queries = queries;
  }
  for (auto& closed : Touch(index)) closing.push_back(std::move(closed));
  return queries;
}

QueryResult<std::vector<EpisodeInfo>> EpisodeLibrary::List() const {
  std::vector<EpisodeInfo> infos(episodes_.size());
  std::vector<std::shared_ptr<const EpisodeQueries>> open(episodes_.size());
  std::vector<std::size_t> unfinished;
  {
    std::lock_guard lock(mutex_);
    for (std::size_t i = 0; i < episodes_.size(); ++i) {
      open[i] = episodes_[i].queries;
      if (open[i]) continue;
      infos[i] = InfoOf(episodes_[i].summary);
      if (!episodes_[i].summary.finished) unfinished.push_back(i);
    }
  }
  // The files are asked without the lock; an open one may be closed meanwhile, but it stays
  // valid while `open` holds it.
  for (std::size_t i = 0; i < episodes_.size(); ++i) {
    if (!open[i]) continue;
    QueryResult<EpisodeInfo> info = open[i]->Episode();
    if (!info) return std::unexpected(info.error());
    infos[i] = std::move(*info);
  }
  for (const std::size_t i : unfinished) {
    auto summary = SummarizeEpisode(episodes_[i].path);
    if (!summary) return std::unexpected(FileFailed("probe", episodes_[i].id, summary.error()));
    infos[i] = InfoOf(*summary);
    std::lock_guard lock(mutex_);
    episodes_[i].summary = std::move(*summary);
  }
  return infos;
}

std::size_t EpisodeLibrary::open_count() const {
  std::lock_guard lock(mutex_);
  return recent_.size();
}

}  // namespace simrip
