#include "recorder/recorder.hpp"

#include <algorithm>

#include "world/codec.hpp"

namespace simrip {

TrackRow TrackRowOf(const ObjectState& object, Tick tick) {
  TrackRow row;
  row.id = object.id;
  row.tick = tick;
  for (int i = 0; i < 3; ++i) {
    row.position_um[i] = ToMicro(object.body.position[i]);
    row.velocity_um_s[i] = ToMicro(object.body.linear_velocity[i]);
  }
  row.status = object.status;
  row.last_seen = object.last_seen;
  return row;
}

Recorder::Recorder(const WorldModel& model, EpisodeWriter& writer, const RecorderOptions& options)
    : world_(model), writer_(writer), options_(options) {
  writer_.AddKeyframe(0, EncodeState(world_.Save()));
  // Durable at once, so a recorder killed before its first period still leaves tick 0. A
  // failure here is sticky in the writer and comes back from the next Step or Finish.
  (void)writer_.Commit(0);
}

std::expected<void, StoreError> Recorder::Step(const TickInput& input) {
  events_.clear();
  world_.Step(input, events_);
  const Tick tick = world_.tick();
  writer_.AddInput(tick, EncodeInput(input));
  for (const Event& event : events_) writer_.AddEvent(event);

  const bool keyframe = tick % options_.keyframe_period == 0;
  const bool track = tick % options_.track_period == 0;
  const bool appeared = std::any_of(events_.begin(), events_.end(),
                                    [](const Event& e) { return e.type == EventType::kAppeared; });
  if (keyframe || track || appeared) {
    const WorldState state = world_.Save();
    for (const Event& event : events_) {
      if (event.type != EventType::kAppeared) continue;
      writer_.AddObject({event.object, state.Find(event.object)->properties, tick});
    }
    if (keyframe) writer_.AddKeyframe(tick, EncodeState(state));
    if (track) WriteTrack(state);
  }
  if (tick % options_.commit_period == 0) {
    if (auto done = writer_.Commit(tick); !done) return done;
    committed_ = tick;
  }
  return {};
}

void Recorder::WriteTrack(const WorldState& state) {
  for (const ObjectState& object : state.objects) {
    TrackRow row = TrackRowOf(object, state.tick);
    auto [last, inserted] = last_rows_.try_emplace(object.id, row);
    TrackRow previous = last->second;
    previous.tick = row.tick;
    if (!inserted && previous == row) continue;
    last->second = row;
    writer_.AddTrack(row);
  }
}

std::expected<void, StoreError> Recorder::Flush() {
  if (world_.tick() == committed_) return {};
  if (auto done = writer_.Commit(world_.tick()); !done) return done;
  committed_ = world_.tick();
  return {};
}

std::expected<void, StoreError> Recorder::Finish() {
  if (auto done = writer_.Finish(world_.tick()); !done) return done;
  committed_ = world_.tick();
  return {};
}

}  // namespace simrip
