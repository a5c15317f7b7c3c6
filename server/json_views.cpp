// SimRip — the JSON shapes of the API (server/openapi.json), built from the query service's views.
#include "server/json_views.hpp"

#include <charconv>

#include <nlohmann/json.hpp>

#include "server/weight_category.hpp"

namespace simrip {
namespace {

//! Sensor readings are floats; widening 0.1f gives 0.10000000149011612 in JSON. Going through
//! the float's shortest decimal form gives the double a client would expect ("0.1").
double ShortestDouble(float value) {
  char text[32];
  auto [end, error] = std::to_chars(text, text + sizeof text, value);
  if (error != std::errc()) return value;
  double result = value;
  std::from_chars(text, end, result);
  return result;
}

template <std::size_t N>
nlohmann::json FloatArray(const std::array<float, N>& values) {
  nlohmann::json out = nlohmann::json::array();
  for (float value : values) out.push_back(ShortestDouble(value));
  return out;
}

nlohmann::json SizeJson(const ObjectProperties& properties) {
  if (properties.shape == Shape::kBall) return {{"radius", properties.radius}};
  return {{"x", properties.size[0]}, {"y", properties.size[1]}, {"z", properties.size[2]}};
}

nlohmann::json RobotJson(const RobotView& robot) {
  return {{"joints", FloatArray(robot.reading.joints)},
          {"forces", FloatArray(robot.reading.forces)},
          {"gripper", ShortestDouble(robot.reading.gripper)},
          {"head_pose", {{"position", robot.head_position}, {"quaternion", robot.head_quaternion}}},
          {"holding", robot.holding ? nlohmann::json(FormatObjectId(*robot.holding)) : nlohmann::json(nullptr)}};
}

nlohmann::json ObjectList(const std::vector<ObjectView>& objects) {
  nlohmann::json out = nlohmann::json::array();
  for (const ObjectView& object : objects) out.push_back(ObjectJson(object));
  return out;
}

//! null while nothing is committed: a recorder has created the file but not yet written tick 0.
nlohmann::json LatestTime(Tick latest_tick, double t_latest) {
  return latest_tick < 0 ? nlohmann::json(nullptr) : nlohmann::json(t_latest);
}

}  // namespace

nlohmann::json ObjectJson(const ObjectView& object) {
  const ObjectProperties& properties = object.properties;
  const auto& rgb = properties.color.rgb;
  return {{"id", FormatObjectId(object.id)},
          {"shape", ShapeName(properties.shape)},
          {"color", {{"name", properties.color.name}, {"rgb", {rgb[0], rgb[1], rgb[2]}}}},
          {"size", SizeJson(properties)},
          {"mass", properties.mass},
          {"position", object.position},
          {"velocity", object.velocity},
          {"status", StatusName(object.status)},
          {"last_seen", object.last_seen},
          {"weight", object.weight ? nlohmann::json{{"value", *object.weight}, {"category", WeightCategory(*object.weight)}}
                                   : nlohmann::json(nullptr)}};
}

nlohmann::json WorldJson(const WorldView& world) {
  nlohmann::json out = ObjectsJson(world);
  out["robot"] = world.robot ? RobotJson(*world.robot) : nlohmann::json(nullptr);
  out["user"] = world.user_head ? nlohmann::json{{"head", *world.user_head}}
                                : nlohmann::json(nullptr);
  return out;
}

nlohmann::json ObjectsJson(const WorldView& world) {
  return {{"t", world.t}, {"tick", world.tick}, {"objects", ObjectList(world.objects)}};
}

nlohmann::json ObjectAtTimeJson(const ObjectAtTime& answer) {
  nlohmann::json out = ObjectJson(answer.object);
  out["t"] = answer.t;
  out["tick"] = answer.tick;
  return out;
}

nlohmann::json TrackJson(ObjectId id, const std::vector<TrackSample>& samples) {
  nlohmann::json list = nlohmann::json::array();
  for (const TrackSample& sample : samples) {
    list.push_back({{"t", sample.t},
                    {"tick", sample.tick},
                    {"position", sample.position},
                    {"status", StatusName(sample.status)}});
  }
  return {{"id", FormatObjectId(id)}, {"samples", std::move(list)}};
}

nlohmann::json EventJson(double t, const Event& event) {
  nlohmann::json json = {{"t", t}, {"tick", event.tick}, {"type", EventTypeName(event.type)}};
  if (event.object != 0) json["object"] = FormatObjectId(event.object);
  if (event.other != 0) json["other"] = FormatObjectId(event.other);
  return json;
}

nlohmann::json EpisodeJson(const EpisodeInfo& episode) {
  return {{"id", episode.id},
          {"scenario", episode.scenario},
          {"seed", episode.seed},
          {"started_at", episode.started_at},
          {"dt", episode.dt},
          {"t_first", 0.0},  // an episode's time starts at its first tick
          {"t_latest", LatestTime(episode.latest_tick, episode.t_latest)},
          {"tick_latest", episode.latest_tick},
          {"recording", episode.recording},
          {"finished", episode.finished},
          {"object_count", episode.object_count},
          {"size_bytes", episode.size_bytes},
          {"scene_file", episode.scene_file.empty() ? nlohmann::json() : nlohmann::json(episode.scene_file)}};
}

nlohmann::json HealthJson(const EpisodeStatus& episode) {
  return {{"status", "ok"},
          {"episode", episode.id},
          {"t_latest", LatestTime(episode.latest_tick, episode.t_latest)},
          {"recording", episode.recording}};
}

nlohmann::json IngestJson(const IngestTally& tally) {
  nlohmann::json by = nlohmann::json::object();
  for (const auto& [reason, count] : tally.rejected_by) by[reason] = count;
  return {{"accepted", tally.accepted}, {"rejected", tally.rejected}, {"rejected_by", by}};
}

nlohmann::json FrameAcceptedJson(const FrameAccepted& frame) {
  return {{"t", frame.t}, {"tick", frame.tick}, {"frame_t", frame.frame_t}, {"accepted", true}, {"objects", frame.objects}};
}

}  // namespace simrip
