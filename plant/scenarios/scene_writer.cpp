// SimRip — writing a Scene as scene-file JSON that reads back as the same scene, leaving out
// what the format defaults.
#include "plant/scenarios/scene_format.hpp"

#include <algorithm>
#include <vector>

namespace simrip::scene_format {
namespace {

Json ColourJson(const TrueColour& colour) {
  if (!colour.name.empty()) return colour.name;
  return Json::array({colour.rgb[0], colour.rgb[1], colour.rgb[2]});
}

Json SizeJson(const Eigen::Vector3d& size) {
  if (size.x() == size.y() && size.x() == size.z()) return size.x();
  return Json::array({size.x(), size.y(), size.z()});
}

Json ObjectJson(const SceneObject& object) {
  Json json = {{"name", object.name},
               {"shape", ShapeName(object.shape)},
               {"size", SizeJson(object.size)},
               {"color", ColourJson(object.colour)},
               {"mass", object.mass},
               {"position", {object.position.x(), object.position.y()}}};
  if (!object.velocity.isZero(0.0)) json["velocity"] = {object.velocity.x(), object.velocity.y(), object.velocity.z()};
  return json;
}

Json PointJson(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

std::string_view ActionName(Kind kind) {
  std::span<const ActionForm> forms = IsUserAction(kind) ? std::span<const ActionForm>(kUserForms) : kRobotForms;
  return std::ranges::find(forms, kind, &ActionForm::kind)->name;
}

Json ActionJson(const SceneAction& action, double previous_at) {
  Json json = {{"action", ActionName(action.kind)}};
  if (action.at != previous_at) json["at"] = action.at;
  switch (action.kind) {
    case Kind::kUserWait:
    case Kind::kRobotWait:
      json["seconds"] = action.seconds;
      break;
    case Kind::kPush:
    case Kind::kDrag:
      json["object"] = action.object;
      json["to"] = {action.point.x(), action.point.y()};
      if (action.speed != (action.kind == Kind::kPush ? kDefaultPushSpeed : kDefaultDragSpeed)) {
        json["speed"] = action.speed;
      }
      break;
    case Kind::kHover:
      json["point"] = PointJson(action.point);
      json["seconds"] = action.seconds;
      break;
    case Kind::kMoveSeat:
      json["seat"] = action.seat;
      json["seconds"] = action.seconds;
      break;
    case Kind::kLookAt:
      json["point"] = PointJson(action.point);
      break;
    case Kind::kWeigh:
      json["object"] = action.object;
      break;
  }
  if (action.amid_commands) json["amid_commands"] = true;
  return json;
}

Json ScriptJson(const std::vector<SceneAction>& actions) {
  Json user = Json::array(), robot = Json::array();
  double user_at = 0.0, robot_at = 0.0;
  for (const SceneAction& action : actions) {
    const bool by_user = IsUserAction(action.kind);
    double& previous_at = by_user ? user_at : robot_at;
    (by_user ? user : robot).push_back(ActionJson(action, previous_at));
    previous_at = action.at;
  }
  Json script = Json::object();
  if (!user.empty()) script["user"] = std::move(user);
  if (!robot.empty()) script["robot"] = std::move(robot);
  return script;
}

//! Every field of the light: a change is read over the light before it, so it must say all.
Json LightJson(const render::Light& light) {
  return {{"toward", PointJson(light.toward_light_W)},
          {"ambient", light.ambient},
          {"shadows", light.casts_shadows},
          {"softness", light.softness},
          {"specular", light.specular},
          {"shininess", light.shininess},
          {"colour", {light.tint[0], light.tint[1], light.tint[2]}}};
}

}  // namespace

Json SceneJson(const Scene& scene) {
  Json json = {{"name", scene.name}};
  if (!scene.description.empty()) json["description"] = scene.description;
  json["seconds"] = scene.seconds;
  json["user"] = {{"seat", scene.seat}};
  json["robot"] = {{"look_at", PointJson(scene.look_at)}};
  if (scene.light != RoomLight()) json["light"] = LightJson(scene.light);
  for (const LightChange& change : scene.light_changes) {
    Json light = LightJson(change.light);
    light["at"] = change.at;
    json["light_changes"].push_back(std::move(light));
  }
  if (scene.camera_drift != CameraDrift{}) {
    json["camera"] = {{"exposure_drift", scene.camera_drift.exposure},
                      {"white_balance_drift", scene.camera_drift.white_balance},
                      {"drift_period", scene.camera_drift.period}};
  }
  json["objects"] = Json::array();
  for (const SceneObject& object : scene.objects) json["objects"].push_back(ObjectJson(object));
  if (!scene.actions.empty()) json["script"] = ScriptJson(scene.actions);
  return json;
}

}  // namespace simrip::scene_format
