// SimRip — the episodes a server answers for: one, or a library of files opened lazily. The
// handler resolves a request's `episode=ID` here, then asks that episode's QueryService.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "query/query_service.hpp"

namespace simrip {

class EpisodeCatalog {
 public:
  virtual ~EpisodeCatalog() = default;

  //! Every episode, ordered by id, each as /v1/episodes lists it.
  virtual QueryResult<std::vector<EpisodeInfo>> List() const = 0;
  //! The episode `id` names; an empty id means the default: the only episode, or the one that
  //! started latest. kUnknownEpisode (naming a few ids to use) when there is no such episode;
  //! kInternal when its file fails to open. The service stays valid while the pointer is held.
  virtual QueryResult<std::shared_ptr<const QueryService>> Find(std::string_view id) const = 0;
  //! How many episodes List would give, without opening any.
  virtual std::size_t size() const = 0;
  //! The id an empty id means (Find's default), without opening any episode.
  virtual QueryResult<std::string> DefaultId() const = 0;
};

//! One QueryService as a catalog (simrip demo, ingest, tests): every id but its own is unknown.
class SingleEpisode final : public EpisodeCatalog {
 public:
  //! `service` must outlive the catalog.
  explicit SingleEpisode(const QueryService& service);
  QueryResult<std::vector<EpisodeInfo>> List() const override;
  QueryResult<std::shared_ptr<const QueryService>> Find(std::string_view id) const override;
  std::size_t size() const override { return 1; }
  QueryResult<std::string> DefaultId() const override;

 private:
  std::shared_ptr<const QueryService> service_;  //!< non-owning
};

}  // namespace simrip
