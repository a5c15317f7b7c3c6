#include "query/episode_queries.hpp"

#include <algorithm>

#include "query/object_views.hpp"
#include "world/codec.hpp"

namespace simrip {
namespace {

QueryError Error(QueryError::Code code, std::string message) { return {code, std::move(message)}; }

QueryError UnknownObject(ObjectId id) {
  return Error(QueryError::Code::kUnknownObject,
               "no object " + FormatObjectId(id) + " in this episode; GET /v1/objects lists them");
}

//! Runs a query, turning a file that fails under us into an internal error (errors are converted at the boundary: docs/ARCHITECTURE.md, section 5).
template <typename Fn>
auto Guarded(Fn&& fn) -> decltype(fn()) {
  try {
    return fn();
  } catch (const StoreFailure& failure) {
    return std::unexpected(Error(QueryError::Code::kInternal, failure.what()));
  }
}

//! The ticks of from..to, which must be in order.
QueryResult<std::pair<Tick, Tick>> ResolveRange(const EpisodeClock& clock, TimeSpec from, TimeSpec to, Tick latest) {
  const auto first = clock.Resolve(from, latest);
  if (!first) return std::unexpected(first.error());
  const auto last = clock.Resolve(to, latest);
  if (!last) return std::unexpected(last.error());
  if (*first > *last) return std::unexpected(Error(QueryError::Code::kBadRequest, "from must not be after to"));
  return std::pair{*first, *last};
}

}  // namespace

class EpisodeQueries::Lease {
 public:
  Lease(const EpisodeQueries& owner, std::unique_ptr<StateReconstructor> item)
      : owner_(owner), item_(std::move(item)) {}
  Lease(Lease&&) = default;
  ~Lease() {
    if (!item_) return;
    std::lock_guard lock(owner_.pool_mutex_);
    owner_.pool_.push_back(std::move(item_));
  }
  StateReconstructor* operator->() const { return item_.get(); }

 private:
  const EpisodeQueries& owner_;
  std::unique_ptr<StateReconstructor> item_;
};

std::expected<std::unique_ptr<EpisodeQueries>, StoreError> EpisodeQueries::Open(const std::filesystem::path& path) {
  auto reader = EpisodeReader::Open(path);
  if (!reader) return std::unexpected(reader.error());
  const EpisodeMeta meta = (*reader)->meta();
  auto model = DecodeModel(meta.model);
  if (!model) {
    return std::unexpected(StoreError{StoreError::Code::kCorrupt, path.string() + ": " + model.error()});
  }
  std::unique_ptr<EpisodeQueries> queries(new EpisodeQueries(path, meta, *model));
  queries->pool_.push_back(std::make_unique<StateReconstructor>(std::move(*reader), *model));
  return queries;
}

EpisodeQueries::EpisodeQueries(std::filesystem::path path, EpisodeMeta meta, WorldModel model)
    : path_(std::move(path)), meta_(std::move(meta)), model_(model), clock_(model_.dt) {}

EpisodeQueries::Lease EpisodeQueries::Borrow() const {
  {
    std::lock_guard lock(pool_mutex_);
    if (!pool_.empty()) {
      auto item = std::move(pool_.back());
      pool_.pop_back();
      return Lease(*this, std::move(item));
    }
  }
  auto reader = EpisodeReader::Open(path_);
  if (!reader) throw StoreFailure(reader.error().message);
  return Lease(*this, std::make_unique<StateReconstructor>(std::move(*reader), model_));
}

QueryResult<EpisodeStatus> EpisodeQueries::Status() const {
  return Guarded([&]() -> QueryResult<EpisodeStatus> {
    Lease lease = Borrow();
    const Tick latest = lease->reader().LatestTick();
    return EpisodeStatus{meta_.episode_id, latest, clock_.SecondsOf(latest), recording_.load()};
  });
}

QueryResult<EpisodeInfo> EpisodeQueries::Episode() const {
  // Finished before the latest tick: once it is true the file no longer grows, so the tick read
  // after it is the last one (read the other way round, a commit could fall in between).
  const QueryResult<bool> finished = Guarded([&]() -> QueryResult<bool> { return Borrow()->reader().Finished(); });
  if (!finished) return std::unexpected(finished.error());
  const auto status = Status();
  if (!status) return std::unexpected(status.error());
  return Guarded([&]() -> QueryResult<EpisodeInfo> {
    Lease lease = Borrow();
    EpisodeInfo info;
    info.id = status->id;
    info.scenario = meta_.scenario;
    info.seed = meta_.seed;
    info.started_at = meta_.started_at;
    info.dt = model_.dt_seconds();
    info.latest_tick = status->latest_tick;
    info.t_latest = status->t_latest;
    info.recording = status->recording;
    info.object_count = lease->reader().Objects().size();
    info.size_bytes = lease->reader().SizeBytes();
    info.scene_file = meta_.scene_file;
    info.finished = *finished;
    return info;
  });
}

QueryResult<WorldView> EpisodeQueries::WorldAt(TimeSpec t) const {
  const QueryResult<StateAtTime> state = StateAt(t);
  if (!state) return std::unexpected(state.error());
  return ViewOf(state->state, model_);
}

bool EpisodeQueries::WeighedBy(EpisodeReader& reader, ObjectId id, Tick tick, Tick latest) const {
  std::lock_guard lock(weighed_mutex_);
  if (latest > weighed_through_) {
    // Events commit with their tick, so through `latest` none is still to come.
    for (const Event& event : reader.Events(weighed_through_ + 1, latest, EventType::kWeighed)) weighed_.push_back(event);
    weighed_through_ = latest;
  }
  return std::any_of(weighed_.begin(), weighed_.end(),
                     [&](const Event& event) { return event.object == id && event.tick <= tick; });
}

QueryResult<ObjectAtTime> EpisodeQueries::ObjectAt(ObjectId id, TimeSpec t) const {
  return Guarded([&]() -> QueryResult<ObjectAtTime> {
    Lease lease = Borrow();
    EpisodeReader& reader = lease->reader();
    const Tick latest = reader.LatestTick();
    const auto tick = clock_.Resolve(t, latest);
    if (!tick) return std::unexpected(tick.error());
    const auto object = reader.Object(id);
    if (!object) {
      return std::unexpected(UnknownObject(id));
    }
    if (object->first_tick > *tick) {
      return std::unexpected(Error(QueryError::Code::kNotYetSeen,
                                   FormatObjectId(id) + " first appeared at t=" +
                                       FormatSeconds(clock_.SecondsOf(object->first_tick)) + "; ask at or after that"));
    }
    ObjectAtTime answer{*tick, clock_.SecondsOf(*tick), {}};
    if (*tick % meta_.track_period == 0 && !WeighedBy(reader, id, *tick, latest)) {
      if (const auto row = reader.TrackAtOrBefore(id, *tick)) {
        answer.object = ViewOf(*object, *row, clock_);
        return answer;
      }
    }
    const WorldState state = lease->StateAt(*tick);
    const ObjectState* found = state.Find(id);
    if (found == nullptr) throw StoreFailure("the episode lists " + FormatObjectId(id) + " but its state lacks it");
    answer.object = ViewOf(*found, clock_);
    return answer;
  });
}

QueryResult<std::vector<TrackSample>> EpisodeQueries::Track(ObjectId id, TimeSpec from, TimeSpec to,
                                                            double step) const {
  return Guarded([&]() -> QueryResult<std::vector<TrackSample>> {
    if (!(step > 0.0) || !std::isfinite(step)) {
      return std::unexpected(Error(QueryError::Code::kBadRequest, "step must be a positive number of seconds"));
    }
    Lease lease = Borrow();
    EpisodeReader& reader = lease->reader();
    const auto range = ResolveRange(clock_, from, to, reader.LatestTick());
    if (!range) return std::unexpected(range.error());
    const auto [first, last] = *range;
    const auto object = reader.Object(id);
    if (!object) {
      return std::unexpected(UnknownObject(id));
    }
    const Tick stride = clock_.StepTicks(step);
    if (static_cast<std::size_t>((last - first) / stride) + 1 > kMaxTrackSamples) {
      return std::unexpected(Error(QueryError::Code::kBadRequest,
                                   "at most " + std::to_string(kMaxTrackSamples) + " samples per track; raise step or narrow from..to"));
    }
    const bool on_grid = first % meta_.track_period == 0 && stride % meta_.track_period == 0;
    if (!on_grid && last - first > kMaxResimulatedTicks) {
      return std::unexpected(Error(QueryError::Code::kBadRequest,
                                   "off the 0.1 s track grid a track may span at most " +
                                       FormatSeconds(clock_.SecondsOf(kMaxResimulatedTicks)) +
                                       " s; narrow from..to or use a step that is a multiple of the grid"));
    }
    std::vector<TrackSample> samples;
    for (Tick tick = first; tick <= last; tick += stride) {
      if (tick < object->first_tick) continue;
      ObjectView view;
      const auto row = on_grid ? reader.TrackAtOrBefore(id, tick) : std::nullopt;
      if (row) {
        view = ViewOf(*object, *row, clock_);
      } else {
        const WorldState state = lease->StateAt(tick);
        view = ViewOf(*state.Find(id), clock_);
      }
      samples.push_back({tick, clock_.SecondsOf(tick), view.position, view.status});
    }
    return samples;
  });
}

QueryResult<std::vector<EventAtTime>> EpisodeQueries::Events(TimeSpec from, TimeSpec to,
                                                             std::optional<EventType> type,
                                                             std::optional<ObjectId> object) const {
  return Guarded([&]() -> QueryResult<std::vector<EventAtTime>> {
    Lease lease = Borrow();
    EpisodeReader& reader = lease->reader();
    const auto range = ResolveRange(clock_, from, to, reader.LatestTick());
    if (!range) return std::unexpected(range.error());
    const auto [first, last] = *range;
    if (object && !reader.Object(*object)) return std::unexpected(UnknownObject(*object));
    // One past the limit tells "too many" without reading them all.
    const std::vector<Event> events = reader.Events(first, last, type, object, static_cast<std::int64_t>(kMaxEvents) + 1);
    if (events.size() > kMaxEvents) {
      return std::unexpected(Error(QueryError::Code::kBadRequest,
                                   "more than " + std::to_string(kMaxEvents) +
                                       " events match; narrow from..to or filter by type or object"));
    }
    std::vector<EventAtTime> answer;
    answer.reserve(events.size());
    for (const Event& event : events) answer.push_back({clock_.SecondsOf(event.tick), event});
    return answer;
  });
}

QueryResult<StateAtTime> EpisodeQueries::StateAt(TimeSpec t) const {
  return Guarded([&]() -> QueryResult<StateAtTime> {
    Lease lease = Borrow();
    const auto tick = clock_.Resolve(t, lease->reader().LatestTick());
    if (!tick) return std::unexpected(tick.error());
    return StateAtTime{*tick, clock_.SecondsOf(*tick), lease->StateAt(*tick)};
  });
}

}  // namespace simrip
