// SimRip — SingleEpisode: one service answering as the whole catalog.
#include "query/episode_catalog.hpp"

namespace simrip {

SingleEpisode::SingleEpisode(const QueryService& service)
    : service_(std::shared_ptr<const QueryService>(), &service) {}

QueryResult<std::vector<EpisodeInfo>> SingleEpisode::List() const {
  QueryResult<EpisodeInfo> episode = service_->Episode();
  if (!episode) return std::unexpected(episode.error());
  return std::vector<EpisodeInfo>{std::move(*episode)};
}

QueryResult<std::string> SingleEpisode::DefaultId() const {
  QueryResult<EpisodeStatus> status = service_->Status();
  if (!status) return std::unexpected(status.error());
  return std::move(status->id);
}

QueryResult<std::shared_ptr<const QueryService>> SingleEpisode::Find(std::string_view id) const {
  if (id.empty()) return service_;
  QueryResult<EpisodeStatus> status = service_->Status();
  if (!status) return std::unexpected(status.error());
  if (status->id != id) {
    return std::unexpected(QueryError{QueryError::Code::kUnknownEpisode,
                                      "no episode '" + std::string(id.substr(0, 80)) + "' on this server; it serves '" +
                                          status->id + "' (see /v1/episodes)"});
  }
  return service_;
}

}  // namespace simrip
