// SimRip — a library of episode files: every episode in some files and folders, listed from a
// light probe of each file and opened for queries only when asked for, a few at a time.
#pragma once

#include <cstddef>
#include <expected>
#include <filesystem>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "query/episode_catalog.hpp"
#include "query/episode_queries.hpp"
#include "schema/episode_store.hpp"

namespace simrip {

struct LibraryOptions {
  //! Episodes kept open for queries at once (at least 1); past it the least recently used closes.
  std::size_t max_open = 16;
};

class EpisodeLibrary final : public EpisodeCatalog {
 public:
  //! Every episode in `paths`, each an episode file or a folder of them (its regular files in
  //! name order, not recursing). In a folder, ground truth (*.truth.db) and files that are not
  //! episodes are skipped with a note; so is a second file with an id already seen. A missing
  //! path, an explicitly named file that is not an episode, or no episode at all is an error
  //! (one line naming the path and why). Each file is only probed (SummarizeEpisode) and
  //! closed again; none stays open.
  static std::expected<std::unique_ptr<EpisodeLibrary>, std::string> Open(
      std::span<const std::filesystem::path> paths, LibraryOptions options = {});

  //! Opened episodes answer for themselves; the rest from their probe, probed again while
  //! they were unfinished (still being recorded, perhaps).
  QueryResult<std::vector<EpisodeInfo>> List() const override;
  //! Opens the episode's EpisodeQueries on first use, closing the least recently used beyond
  //! max_open; a service handed out stays valid while its pointer is held. Thread-safe.
  QueryResult<std::shared_ptr<const QueryService>> Find(std::string_view id) const override;
  std::size_t size() const override { return episodes_.size(); }
  QueryResult<std::string> DefaultId() const override { return episodes_[default_].id; }

  //! One line for each file Open skipped, saying which and why.
  const std::vector<std::string>& notes() const { return notes_; }
  //! How many episodes are open for queries now (at most max_open).
  std::size_t open_count() const;

 private:
  struct Shelved {
    std::filesystem::path path;
    std::string id;
    mutable EpisodeSummary summary;  //!< the latest probe; guarded by mutex_
    mutable std::shared_ptr<const EpisodeQueries> queries;  //!< while open; guarded by mutex_
  };

  EpisodeLibrary(std::vector<Shelved> episodes, std::vector<std::string> notes, LibraryOptions options);
  //! The index of the episode `id` names (the default for an empty id), or size() if none.
  std::size_t IndexOf(std::string_view id) const;
  QueryError UnknownEpisode(std::string_view id) const;
  //! Marks episodes_[index] as just used; returns the services closed to stay within max_open,
  //! for the caller to release after unlocking. mutex_ must be held.
  std::vector<std::shared_ptr<const EpisodeQueries>> Touch(std::size_t index) const;

  std::vector<Shelved> episodes_;  //!< ordered by id
  std::size_t default_ = 0;        //!< the one that started latest (ties: the larger id)
  std::vector<std::string> notes_;
  LibraryOptions options_;
  mutable std::mutex mutex_;
  mutable std::vector<std::size_t> recent_;  //!< indices of open episodes, least recently used first
};

}  // namespace simrip
