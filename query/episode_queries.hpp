// SimRip — the QueryService over one stored episode file.
#pragma once

#include <atomic>
#include <filesystem>
#include <memory>
#include <mutex>
#include <vector>

#include "query/episode_clock.hpp"
#include "query/query_service.hpp"
#include "query/state_reconstructor.hpp"

namespace simrip {

class EpisodeQueries final : public QueryService {
 public:
  //! Opens `path` read-only; fails as EpisodeReader::Open does.
  static std::expected<std::unique_ptr<EpisodeQueries>, StoreError> Open(const std::filesystem::path& path);

  //! Told by whoever records into the file, so /v1/health can say so.
  void SetRecording(bool recording) { recording_ = recording; }

  QueryResult<EpisodeStatus> Status() const override;
  QueryResult<EpisodeInfo> Episode() const override;
  QueryResult<WorldView> WorldAt(TimeSpec t) const override;
  QueryResult<ObjectAtTime> ObjectAt(ObjectId id, TimeSpec t) const override;
  QueryResult<std::vector<TrackSample>> Track(ObjectId id, TimeSpec from, TimeSpec to,
                                              double step) const override;
  QueryResult<std::vector<EventAtTime>> Events(TimeSpec from, TimeSpec to, std::optional<EventType> type,
                                               std::optional<ObjectId> object) const override;
  QueryResult<StateAtTime> StateAt(TimeSpec t) const override;
  const WorldModel& Model() const override { return model_; }

  //! How many ticks one track request may re-simulate off the track grid, past which it gets a
  //! clear bad_request.
  static constexpr Tick kMaxResimulatedTicks = 60'000;

 private:
  EpisodeQueries(std::filesystem::path path, EpisodeMeta meta, WorldModel model);

  //! A reconstructor borrowed from the pool for one request, returned when it goes.
  class Lease;
  Lease Borrow() const;
  //! Whether the robot had weighed `id` by `tick` (<= `latest`, the committed tick): track rows
  //! carry no weight, so such an object is answered from its state.
  bool WeighedBy(EpisodeReader& reader, ObjectId id, Tick tick, Tick latest) const;

  std::filesystem::path path_;
  EpisodeMeta meta_;
  WorldModel model_;
  EpisodeClock clock_;
  std::atomic<bool> recording_{false};
  mutable std::mutex pool_mutex_;
  mutable std::vector<std::unique_ptr<StateReconstructor>> pool_;
  //! Every weighing in the file through `weighed_through_`, read once and then only what is
  //! new, so a point query does not scan the whole event history.
  mutable std::mutex weighed_mutex_;
  mutable Tick weighed_through_ = -1;
  mutable std::vector<Event> weighed_;
};

}  // namespace simrip
