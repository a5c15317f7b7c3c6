// SimRip — a QueryService with a small made-up episode, for testing the server without a store.
#pragma once

#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "query/query_service.hpp"

namespace simrip::testing {

//! Episode "ep-test": dt 0.01 s, t_latest 10 s. o1, a blue ball, exists from t=0; o2, a red
//! block, appears at t=2. Events: o1 appeared (t=0), o2 appeared (t=2), o2 left_view (t=2.5),
//! o1 collided with o2 (t=5), user_moved (t=7). Times outside [0, t_latest] answer before_history / after_latest,
//! as a real service would, so tests can see what the handler passes through.
class FakeQueryService : public QueryService {
 public:
  //! One call the handler made, with the arguments it passed.
  struct Call {
    std::string method;  //!< "Status", "Episode", "WorldAt", "ObjectAt", "Track", "Events", "StateAt"
    ObjectId id = 0;
    TimeSpec t{};   //!< WorldAt/ObjectAt/StateAt time; Track's and Events' from
    TimeSpec to{};  //!< Track and Events only
    double step = 0.0;
  };

  std::optional<QueryError> fail;  //!< when set, every method answers this error
  bool throws = false;             //!< when set, every method throws std::runtime_error
  bool with_robot = true;          //!< whether WorldAt reports a robot and a user
  double t_latest = 10.0;
  std::string id = "ep-test";
  std::string started_at = "2024-05-01T10:00:00Z";

  QueryResult<EpisodeStatus> Status() const override;
  QueryResult<EpisodeInfo> Episode() const override;
  QueryResult<WorldView> WorldAt(TimeSpec t) const override;
  QueryResult<ObjectAtTime> ObjectAt(ObjectId id, TimeSpec t) const override;
  QueryResult<std::vector<TrackSample>> Track(ObjectId id, TimeSpec from, TimeSpec to,
                                              double step) const override;
  QueryResult<std::vector<EventAtTime>> Events(TimeSpec from, TimeSpec to, std::optional<EventType> type,
                                               std::optional<ObjectId> object) const override;
  //! The state WorldAt describes: o1 and o2 as bodies, the robot's reading and the user's head.
  QueryResult<StateAtTime> StateAt(TimeSpec t) const override;
  const WorldModel& Model() const override { return model_; }

  std::vector<Call> Calls() const;
  //! The calls other than Status() and Episode(), which the handler uses for bookkeeping.
  std::vector<Call> QueryCalls() const;

 private:
  std::optional<QueryError> Check(const Call& call) const;
  QueryResult<Tick> Resolve(TimeSpec t) const;
  std::optional<ObjectView> ObjectAtTick(ObjectId id, Tick tick) const;

  WorldModel model_;
  mutable std::mutex mutex_;
  mutable std::vector<Call> calls_;
};

}  // namespace simrip::testing
