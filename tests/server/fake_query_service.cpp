// SimRip — a QueryService with a small made-up episode, for testing the server without a store.
#include "tests/server/fake_query_service.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace simrip::testing {
namespace {

constexpr double kDt = 0.01;
constexpr Tick kO2FirstTick = 200;

const std::vector<Event>& FakeEvents() {
  static const std::vector<Event> events = {{0, EventType::kAppeared, 1, 0},
                                            {200, EventType::kAppeared, 2, 0},
                                            {250, EventType::kLeftView, 2, 0},
                                            {500, EventType::kCollided, 1, 2},
                                            {700, EventType::kUserMoved, 0, 0}};
  return events;
}

RobotReading FakeReading() {
  RobotReading reading;
  reading.joints = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f, 0.7f};
  reading.forces = {1.5f, 0.0f, -2.25f, 0.0f, 0.0f, 0.0f, 0.1f};
  reading.gripper = 0.3f;
  return reading;
}

QueryError Error(QueryError::Code code, std::string message) { return {code, std::move(message)}; }

}  // namespace

std::optional<QueryError> FakeQueryService::Check(const Call& call) const {
  {
    std::lock_guard lock(mutex_);
    calls_.push_back(call);
  }
  if (throws) throw std::runtime_error("fake store exploded");
  return fail;
}

QueryResult<Tick> FakeQueryService::Resolve(TimeSpec t) const {
  if (t.latest) return static_cast<Tick>(std::llround(t_latest / kDt));
  if (t.seconds < 0) {
    return std::unexpected(Error(QueryError::Code::kBeforeHistory, "the episode starts at t=0"));
  }
  if (t.seconds > t_latest) {
    return std::unexpected(Error(QueryError::Code::kAfterLatest, "the episode ends earlier"));
  }
  return static_cast<Tick>(std::llround(t.seconds / kDt));
}

std::optional<ObjectView> FakeQueryService::ObjectAtTick(ObjectId id, Tick tick) const {
  ObjectView view;
  view.id = id;
  const double t = static_cast<double>(tick) * kDt;
  if (id == 1) {
    view.properties.shape = Shape::kBall;
    view.properties.radius = 0.03;
    view.properties.color = {"blue", {20, 40, 220}};
    view.properties.mass = 0.05;
    view.position = {0.1 * t, 0.2, 0.03};
    view.velocity = {0.1, 0.0, 0.0};
    view.status = ObjectStatus::kVisible;
    view.last_seen = t;
    return view;
  }
  if (id == 2 && tick >= kO2FirstTick) {
    view.properties.shape = Shape::kBlock;
    view.properties.size = {0.04, 0.05, 0.06};
    view.properties.color = {"red", {230, 10, 10}};
    view.properties.mass = 0.2;
    view.position = {-0.1, -0.2, 0.03};
    view.status = ObjectStatus::kOutOfView;
    view.last_seen = 2.5;
    return view;
  }
  return std::nullopt;
}

QueryResult<EpisodeStatus> FakeQueryService::Status() const {
  if (auto error = Check({.method = "Status"})) return std::unexpected(*error);
  return EpisodeStatus{id, static_cast<Tick>(std::llround(t_latest / kDt)), t_latest, true};
}

QueryResult<EpisodeInfo> FakeQueryService::Episode() const {
  if (auto error = Check({.method = "Episode"})) return std::unexpected(*error);
  EpisodeInfo info;
  info.id = id;
  info.scenario = "two_objects";
  info.seed = 42;
  info.started_at = started_at;
  info.dt = kDt;
  info.latest_tick = static_cast<Tick>(std::llround(t_latest / kDt));
  info.t_latest = t_latest;
  info.recording = true;
  info.object_count = 2;
  info.size_bytes = 123456;
  return info;
}

QueryResult<WorldView> FakeQueryService::WorldAt(TimeSpec t) const {
  if (auto error = Check({.method = "WorldAt", .t = t})) return std::unexpected(*error);
  const QueryResult<Tick> tick = Resolve(t);
  if (!tick) return std::unexpected(tick.error());
  WorldView world;
  world.tick = *tick;
  world.t = static_cast<double>(*tick) * kDt;
  for (ObjectId id : {1u, 2u}) {
    if (auto object = ObjectAtTick(id, *tick)) world.objects.push_back(*object);
  }
  if (with_robot) {
    RobotView robot;
    robot.reading = FakeReading();
    robot.head_position = {-0.4, 0.0, 0.5};
    robot.head_quaternion = {0.5, 0.5, -0.5, 0.5};
    world.robot = robot;
    world.user_head = Vec3{0.6, 0.0, 0.4};
  }
  return world;
}

QueryResult<ObjectAtTime> FakeQueryService::ObjectAt(ObjectId id, TimeSpec t) const {
  if (auto error = Check({.method = "ObjectAt", .id = id, .t = t})) return std::unexpected(*error);
  if (id != 1 && id != 2) {
    return std::unexpected(Error(QueryError::Code::kUnknownObject, "no such object"));
  }
  const QueryResult<Tick> tick = Resolve(t);
  if (!tick) return std::unexpected(tick.error());
  const std::optional<ObjectView> object = ObjectAtTick(id, *tick);
  if (!object) return std::unexpected(Error(QueryError::Code::kNotYetSeen, "appears at t=2"));
  return ObjectAtTime{*tick, static_cast<double>(*tick) * kDt, *object};
}

QueryResult<std::vector<TrackSample>> FakeQueryService::Track(ObjectId id, TimeSpec from,
                                                              TimeSpec to, double step) const {
  if (auto error = Check({.method = "Track", .id = id, .t = from, .to = to, .step = step})) {
    return std::unexpected(*error);
  }
  if (id != 1 && id != 2) {
    return std::unexpected(Error(QueryError::Code::kUnknownObject, "no such object"));
  }
  const QueryResult<Tick> first = Resolve(from);
  if (!first) return std::unexpected(first.error());
  const QueryResult<Tick> last = Resolve(to);
  if (!last) return std::unexpected(last.error());
  std::vector<TrackSample> samples;
  const double from_s = static_cast<double>(*first) * kDt;
  for (long i = 0;; ++i) {
    const double t = from_s + static_cast<double>(i) * step;
    const Tick tick = static_cast<Tick>(std::llround(t / kDt));
    if (tick > *last) break;
    if (auto object = ObjectAtTick(id, tick)) {
      samples.push_back({tick, static_cast<double>(tick) * kDt, object->position, object->status});
    }
  }
  return samples;
}

QueryResult<std::vector<EventAtTime>> FakeQueryService::Events(TimeSpec from, TimeSpec to,
                                                               std::optional<EventType> type,
                                                               std::optional<ObjectId> object) const {
  if (auto error = Check({.method = "Events", .id = object.value_or(0), .t = from, .to = to})) {
    return std::unexpected(*error);
  }
  if (object && *object != 1 && *object != 2) {
    return std::unexpected(Error(QueryError::Code::kUnknownObject, "no such object"));
  }
  const QueryResult<Tick> first = Resolve(from);
  if (!first) return std::unexpected(first.error());
  const QueryResult<Tick> last = Resolve(to);
  if (!last) return std::unexpected(last.error());
  std::vector<EventAtTime> events;
  for (const Event& event : FakeEvents()) {
    if (event.tick < *first || event.tick > *last) continue;
    if (type && event.type != *type) continue;
    if (object && event.object != *object && event.other != *object) continue;
    events.push_back({static_cast<double>(event.tick) * kDt, event});
  }
  return events;
}

QueryResult<StateAtTime> FakeQueryService::StateAt(TimeSpec t) const {
  if (auto error = Check({.method = "StateAt", .t = t})) return std::unexpected(*error);
  const QueryResult<Tick> tick = Resolve(t);
  if (!tick) return std::unexpected(tick.error());
  StateAtTime answer{*tick, static_cast<double>(*tick) * kDt, {}};
  WorldState& state = answer.state;
  state.tick = *tick;
  state.next_id = 3;
  for (ObjectId id : {1u, 2u}) {
    const std::optional<ObjectView> view = ObjectAtTick(id, *tick);
    if (!view) continue;
    ObjectState object;
    object.id = id;
    object.properties = view->properties;
    object.status = view->status;
    object.first_seen = id == 1 ? 0 : kO2FirstTick;
    object.last_seen = static_cast<Tick>(std::llround(view->last_seen / kDt));
    object.body.position = view->position;
    object.body.linear_velocity = view->velocity;
    object.body.rotation = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
    state.objects.push_back(object);
  }
  if (with_robot) {
    state.robot = FakeReading();
    state.user_head = Vec3{0.6, 0.0, 0.4};
  }
  return answer;
}

std::vector<FakeQueryService::Call> FakeQueryService::Calls() const {
  std::lock_guard lock(mutex_);
  return calls_;
}

std::vector<FakeQueryService::Call> FakeQueryService::QueryCalls() const {
  std::vector<Call> calls = Calls();
  std::erase_if(calls, [](const Call& call) { return call.method == "Episode" || call.method == "Status"; });
  return calls;
}

}  // namespace simrip::testing
