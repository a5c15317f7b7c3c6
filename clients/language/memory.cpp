// SimRip — the language client's reads of the server's memory, each cached per utterance.
#include "clients/language/memory.hpp"

#include <algorithm>
#include <cstdio>

namespace simrip::language {
namespace {

using nlohmann::json;

Point ToPoint(const json& value) {
  Point p{};
  for (std::size_t i = 0; i < 3 && i < value.size(); ++i) p[i] = value[i].get<double>();
  return p;
}

ObjectRecord ToObject(const json& o) {
  ObjectRecord record;
  record.id = o.at("id").get<std::string>();
  record.shape = o.at("shape").get<std::string>();
  record.colour_name = o.at("color").at("name").get<std::string>();
  for (std::size_t i = 0; i < 3; ++i) record.rgb[i] = o.at("color").at("rgb")[i].get<int>();
  const json& size = o.at("size");
  if (size.contains("radius")) {
    const double d = 2 * size["radius"].get<double>();
    record.size = {d, d, d};
  } else {
    record.size = {size.at("x").get<double>(), size.at("y").get<double>(), size.at("z").get<double>()};
  }
  record.position = ToPoint(o.at("position"));
  record.status = o.at("status").get<std::string>();
  if (o.contains("weight") && o["weight"].is_object()) {
    record.weight = o["weight"].at("value").get<double>();
    record.weight_category = o["weight"].at("category").get<std::string>();
  }
  return record;
}

//! A malformed answer is reported like a server error, never thrown past the client.
template <typename F>
auto Decode(const json& answer, const std::string& what, F&& decode) -> ApiResult<decltype(decode(answer))> {
  try {
    return decode(answer);
  } catch (const json::exception& e) {
    return std::unexpected(ApiError{200, "bad_answer", "the server's " + what + " answer has an unexpected shape: " + e.what()});
  }
}

}  // namespace

std::string TimeParam(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "t=%.2f", t);
  return text;
}

Point ViewFrame::InView(const Point& p) const {
  const Point d{p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]};
  const auto dot = [&](const Point& axis) { return d[0] * axis[0] + d[1] * axis[1] + d[2] * axis[2]; };
  return {dot(forward), dot(left), d[2]};
}

void Memory::Refresh() {
  now_.reset();
  objects_.clear();
  relations_.clear();
  events_.clear();
  worlds_.clear();
}

ApiResult<double> Memory::Now() {
  if (now_) return *now_;
  auto health = api_.Get("/v1/health");
  if (!health) return std::unexpected(health.error());
  return Decode(*health, "health", [&](const json& h) { return *(now_ = h.at("t_latest").get<double>()); });
}

ApiResult<std::vector<ObjectRecord>> Memory::ObjectsAt(double t) {
  if (auto cached = objects_.find(t); cached != objects_.end()) return cached->second;
  auto answer = api_.Get("/v1/objects?" + TimeParam(t));
  if (!answer) return std::unexpected(answer.error());
  auto decoded = Decode(*answer, "objects", [](const json& a) {
    std::vector<ObjectRecord> objects;
    for (const json& o : a.at("objects")) objects.push_back(ToObject(o));
    return objects;
  });
  if (decoded) objects_[t] = *decoded;
  return decoded;
}

ApiResult<std::vector<ObjectRecord>> Memory::PresentAt(double t) {
  auto objects = ObjectsAt(t);
  if (!objects) return objects;
  std::erase_if(*objects, [](const ObjectRecord& o) { return o.status == "gone"; });
  return objects;
}

ApiResult<std::vector<RelationHit>> Memory::Relation(double t, const std::string& viewer, const std::string& relation,
                                                     const std::string& ref, const std::string& ref2) {
  const auto key = std::make_tuple(t, viewer, relation, ref, ref2);
  auto cached = relations_.find(key);
  if (cached == relations_.end()) {
    auto answer = api_.Get("/v1/relations?" + TimeParam(t) + "&" + viewer + "&relation=" + relation + "&ref=" + ref +
                           (ref2.empty() ? std::string() : "&ref2=" + ref2));
    if (!answer) return std::unexpected(answer.error());
    cached = relations_.emplace(key, std::move(*answer)).first;
  }
  return Decode(cached->second, "relations", [](const json& a) {
    std::vector<RelationHit> hits;
    for (const json& o : a.at("objects")) {
      hits.push_back({o.at("id").get<std::string>(), o.at("score").get<double>(), ToPoint(o.at("position_in_view"))});
    }
    return hits;
  });
}

ApiResult<ViewFrame> Memory::UserFrame(double t) {
  // Every relations answer carries the viewer's frame; near is the cheapest to ask.
  const std::string viewer = "viewer=user";
  if (auto hits = Relation(t, viewer, "near", "viewer"); !hits) return std::unexpected(hits.error());
  const json& answer = relations_.at(std::make_tuple(t, viewer, std::string("near"), std::string("viewer"), std::string()));
  return Decode(answer, "relations", [](const json& a) {
    const json& f = a.at("frame");
    return ViewFrame{ToPoint(f.at("origin")), ToPoint(f.at("forward")), ToPoint(f.at("left"))};
  });
}

ApiResult<std::vector<EventRecord>> Memory::Events(const std::string& type) {
  if (auto cached = events_.find(type); cached != events_.end()) return cached->second;
  auto answer = api_.Get("/v1/events?type=" + type);
  if (!answer) return std::unexpected(answer.error());
  auto decoded = Decode(*answer, "events", [](const json& a) {
    std::vector<EventRecord> events;
    for (const json& e : a.at("events")) {
      events.push_back({e.at("t").get<double>(), e.at("type").get<std::string>(), e.value("object", std::string())});
    }
    return events;
  });
  if (decoded) events_[type] = *decoded;
  return decoded;
}

ApiResult<nlohmann::json> Memory::WorldAt(double t) {
  if (auto cached = worlds_.find(t); cached != worlds_.end()) return cached->second;
  auto answer = api_.Get("/v1/world?" + TimeParam(t));
  if (!answer) return std::unexpected(answer.error());
  return worlds_[t] = std::move(*answer);
}

ApiResult<std::optional<std::string>> Memory::HeldAt(double t) {
  auto world = WorldAt(t);
  if (!world) return std::unexpected(world.error());
  return Decode(*world, "world", [](const json& w) -> std::optional<std::string> {
    const json& robot = w.at("robot");
    if (!robot.is_object() || !robot.contains("holding") || !robot["holding"].is_string()) return std::nullopt;
    return robot["holding"].get<std::string>();
  });
}

ApiResult<std::optional<Point>> Memory::UserHeadAt(double t) {
  auto world = WorldAt(t);
  if (!world) return std::unexpected(world.error());
  return Decode(*world, "world", [](const json& w) -> std::optional<Point> {
    const json& user = w.at("user");
    if (!user.is_object() || !user.contains("head") || !user["head"].is_array()) return std::nullopt;
    return ToPoint(user["head"]);
  });
}

ApiResult<Point> Memory::RobotHeadAt(double t) {
  auto world = WorldAt(t);
  if (!world) return std::unexpected(world.error());
  return Decode(*world, "world", [](const json& w) { return ToPoint(w.at("robot").at("head_pose").at("position")); });
}

ApiResult<Point> Memory::PredictedPosition(const std::string& id, double horizon) {
  auto answer = api_.Post("/v1/simulate", json{{"t", "latest"}, {"horizon", horizon}, {"changes", json::array()}});
  if (!answer) return std::unexpected(answer.error());
  return Decode(*answer, "simulate", [&](const json& a) {
    for (const json& track : a.at("tracks")) {
      if (track.at("id") == id) return ToPoint(track.at("samples").back().at("position"));
    }
    throw json::other_error::create(501, "no track for " + id, nullptr);
  });
}

ApiResult<double> Memory::Start() {
  auto appeared = Events("appeared");
  if (!appeared) return std::unexpected(appeared.error());
  if (appeared->empty()) return Now();
  // The objecter instantiates what the first frames show within about a second.
  auto now = Now();
  if (!now) return now;
  return std::min(appeared->front().t + 1.0, *now);
}

}  // namespace simrip::language
