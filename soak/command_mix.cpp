#include "soak/command_mix.hpp"

#include <algorithm>

#include "ports/command_sink.hpp"

namespace simrip {
namespace {

using nlohmann::json;

constexpr double kFreeGap = 0.1;  //!< m from every other object's centre

struct Choice {
  const char* action;
  double weight;
};

const char* Pick(std::mt19937_64& random, const std::vector<Choice>& choices) {
  double total = 0.0;
  for (const Choice& choice : choices) total += choice.weight;
  double draw = std::uniform_real_distribution<double>(0.0, total)(random);
  for (const Choice& choice : choices) {
    if ((draw -= choice.weight) <= 0.0) return choice.action;
  }
  return choices.back().action;
}

//! A point of the spread's area at least kFreeGap from every object; the freest of 200 draws
//! otherwise.
Eigen::Vector3d FreePlace(std::mt19937_64& random, const std::vector<ModelObject>& objects, const TabletopSpread& spread) {
  std::uniform_real_distribution<double> x(spread.x_min, spread.x_max), y(-spread.y_max, spread.y_max);
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  double best_room = -1.0;
  for (int draw = 0; draw < 200 && best_room < kFreeGap; ++draw) {
    const Eigen::Vector3d place(x(random), y(random), 0.0);
    double room = 1e9;
    for (const ModelObject& object : objects) room = std::min(room, (object.position - place).head<2>().norm());
    if (room > best_room) {
      best_room = room;
      best = place;
    }
  }
  return best;
}

//! A put relative to one of `others` (two for between), any placement but a free place.
PlannedCommand PutRelative(std::mt19937_64& random, const std::vector<ModelObject>& others) {
  const auto any = [&](const std::vector<ModelObject>& from) {
    return from[std::uniform_int_distribution<std::size_t>(0, from.size() - 1)(random)].id;
  };
  std::string placement(kPlacementNames[std::uniform_int_distribution<std::size_t>(1, kPlacementNames.size() - 1)(random)]);
  if (placement == "between" && others.size() < 2) placement = "next_to";
  PlannedCommand planned{"put", any(others), placement, "", {{"action", "put"}}};
  if (placement == "between") {
    do {
      planned.second = any(others);
    } while (planned.second == planned.target);
    planned.body["between"] = {planned.target, planned.second};
    return planned;
  }
  planned.body[placement] = planned.target;
  const bool sided = placement == "left_of" || placement == "right_of" || placement == "in_front_of" ||
                     placement == "behind" || placement == "other_side_of";
  if (sided) planned.body["viewer"] = "robot";  // the truth's judge takes the robot's view, which it knows exactly
  return planned;
}

}  // namespace

std::vector<ModelObject> ModelObjects(const json& answer) {
  std::vector<ModelObject> objects;
  for (const json& object : answer.at("objects")) {
    if (object.at("status") == "gone") continue;
    const json& position = object.at("position");
    const json& size = object.at("size");
    const double footprint = size.contains("radius") ? 2.0 * size["radius"].get<double>()
                                                      : std::max(size["x"].get<double>(), size["y"].get<double>());
    const Eigen::Vector3d centre(position[0].get<double>(), position[1].get<double>(), position[2].get<double>());
    objects.push_back({object.at("id").get<std::string>(), centre, footprint, object.at("status").get<std::string>()});
  }
  return objects;
}

PlannedCommand NextCommand(std::mt19937_64& random, const std::vector<ModelObject>& objects, const std::string& held,
                           const TabletopSpread& spread) {
  std::vector<ModelObject> others;
  for (const ModelObject& object : objects) {
    if (object.id != held) others.push_back(object);
  }
  const auto any_other = [&] { return others[std::uniform_int_distribution<std::size_t>(0, others.size() - 1)(random)].id; };
  const std::string action = held.empty() || others.empty()
      ? Pick(random, {{"touch", 3}, {"grasp", 3}, {"weigh", 2}, {"look_at", 2}, {"stop", 1}})
      : Pick(random, {{"lift", 2}, {"put", 3}, {"put_relative", 3}, {"release", 1}, {"look_at", 1}});
  if (held.empty() && others.empty()) {
    return {"look_at", "", "", "", {{"action", "look_at"}, {"point", {(spread.x_min + spread.x_max) / 2.0, 0.0, 0.0}}}};
  }
  if (action == "lift") return {"lift", "", "", "", {{"action", "lift"}, {"height", 0.1}}};
  if (action == "release") return {"release", "", "", "", {{"action", "release"}}};
  if (action == "stop") return {"stop", "", "", "", {{"action", "wait"}, {"seconds", 30}}};
  if (action == "put") {
    const Eigen::Vector3d place = FreePlace(random, objects, spread);
    return {"put", "", "", "", {{"action", "put"}, {"place", {place.x(), place.y(), 0.0}}}};
  }
  if (action == "put_relative") return PutRelative(random, others);
  const std::string target = any_other();
  return {action, target, "", "", {{"action", action}, {"object", target}}};
}

}  // namespace simrip
