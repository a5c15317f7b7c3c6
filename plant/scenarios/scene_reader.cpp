// SimRip — reading a scene file's JSON into a Scene: every field's presence, type and form
// checked, with the JSON path of the first one wrong.
#include "plant/scenarios/scene_format.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "plant/scenarios/layout.hpp"

namespace simrip::scene_format {
namespace {

//! "a string "heavy"", "an array", …: what the file gave instead, for a type error.
std::string Described(const Json& value) {
  const std::string shown = Shortened(value.dump());
  if (value.is_string()) return Cat({"a string ", shown});
  if (value.is_number()) return Cat({"the number ", shown});
  if (value.is_boolean()) return Cat({"the boolean ", shown});
  if (value.is_array()) return Cat({"an array ", shown});
  if (value.is_object()) return "an object {…}";
  return "null";
}

//! The text of a nlohmann exception without its "[json.exception.…] " prefix.
std::string_view WithoutExceptionId(std::string_view what) {
  const std::size_t end = what.find("] ");
  return end == std::string_view::npos ? what : what.substr(end + 2);
}

//! "line 3, column 15" of the byte nlohmann stopped at (1-based, counting that byte).
std::string LineAndColumn(std::string_view text, std::size_t byte) {
  const std::size_t offset = std::min(byte == 0 ? 0 : byte - 1, text.size());
  const std::string_view before = text.substr(0, offset);
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
  const std::size_t line_start = before.rfind('\n');
  const std::size_t column = line_start == std::string_view::npos ? offset + 1 : offset - line_start;
  return Cat({"line ", Num(line), ", column ", Num(column)});
}

// nlohmann keeps the last of a key given twice, silently; a scene file refuses it, as the
// copy is most likely an edit that was meant to replace the first.
class DuplicateKeyCheck {
 public:
  bool operator()(int /*depth*/, Json::parse_event_t event, Json& parsed) {
    using Event = Json::parse_event_t;
    if (event == Event::object_start) open_objects_.emplace_back();
    if (event == Event::object_end) open_objects_.pop_back();
    if (event == Event::key && !open_objects_.back().insert(parsed.get<std::string>()).second) {
      Fail("", Cat({"the key ", Quoted(parsed.get<std::string>()), " appears twice in one object; keep one"}));
    }
    return true;
  }

 private:
  std::vector<std::set<std::string>> open_objects_;
};


void RequireObject(const Json& value, const std::string& path, std::string_view what) {
  if (!value.is_object()) Fail(path, Cat({"must be ", what, " {…}; got ", Described(value)}));
}

//! Refuses the first field of `object` not in `allowed`; `what` names the thing that takes them.
void RequireKnownFields(const Json& object, const std::string& path, std::span<const std::string_view> allowed,
                        std::string_view what) {
  for (const auto& [key, value] : object.items()) {
    if (std::ranges::find(allowed, key) != allowed.end()) continue;
    Fail(Field(path, key), Cat({"unknown field ", Quoted(key), "; ", what, " takes ", Joined(allowed)}));
  }
}

const Json* Find(const Json& object, std::string_view key) {
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

const Json& Required(const Json& object, const std::string& path, std::string_view key, std::string_view hint) {
  const Json* value = Find(object, key);
  if (value == nullptr) Fail(Field(path, key), Cat({"missing; ", hint}));
  return *value;
}

double ReadNumber(const Json& value, const std::string& path) {
  if (!value.is_number()) Fail(path, Cat({"must be a number; got ", Described(value)}));
  return value.get<double>();
}

std::string ReadString(const Json& value, const std::string& path) {
  if (!value.is_string()) Fail(path, Cat({"must be a string; got ", Described(value)}));
  return value.get<std::string>();
}

template <int N>
Eigen::Vector<double, N> ReadVector(const Json& value, const std::string& path, std::string_view form) {
  if (!value.is_array() || value.size() != N) {
    Fail(path, Cat({"must be ", form, " (", Num(std::size_t{N}), " numbers); got ", Described(value)}));
  }
  Eigen::Vector<double, N> v;
  for (int i = 0; i < N; ++i) v[i] = ReadNumber(value[static_cast<std::size_t>(i)], Index(path, static_cast<std::size_t>(i)));
  return v;
}

PlantShape ReadShape(const Json& value, const std::string& path) {
  const std::string name = ReadString(value, path);
  if (name == "block") return PlantShape::kBlock;
  if (name == "ball") return PlantShape::kBall;
  Fail(path, Cat({"unknown shape ", Quoted(name), "; use \"block\" or \"ball\""}));
}

Eigen::Vector3d ReadSize(const Json& value, const std::string& path, PlantShape shape) {
  if (value.is_number()) return Eigen::Vector3d::Constant(value.get<double>());
  if (value.is_array() && shape == PlantShape::kBall) {
    Fail(path, "a ball's size is one number, its diameter in metres; give e.g. 0.06, not an array");
  }
  if (value.is_array()) return ReadVector<3>(value, path, "[sx, sy, sz]");
  Fail(path, Cat({"must be a number (metres) or, for a block, [sx, sy, sz]; got ", Described(value)}));
}

TrueColour NamedColour(const std::string& name, const std::string& path) {
  if (std::ranges::find(kColourNames, name) == kColourNames.end()) {
    Fail(path, Cat({"unknown colour ", Quoted(name), "; use ", Joined(kColourNames),
                    " or [r, g, b] with each a whole number 0..255"}));
  }
  return TokenColour(name);
}

TrueColour RgbColour(const Json& value, const std::string& path) {
  if (value.size() != 3) Fail(path, Cat({"must be [r, g, b] (3 whole numbers 0..255); got ", Described(value)}));
  static constexpr std::string_view kComponents[] = {"r", "g", "b"};
  TrueColour colour;
  for (std::size_t i = 0; i < 3; ++i) {
    const Json& c = value[i];
    const bool whole = c.is_number() && std::floor(c.get<double>()) == c.get<double>();
    if (!whole || c.get<double>() < 0.0 || c.get<double>() > 255.0) {
      Fail(path, Cat({"component ", kComponents[i], " is ", Described(c), "; r, g and b are whole numbers 0..255"}));
    }
    colour.rgb[i] = static_cast<std::uint8_t>(c.get<double>());
  }
  return colour;
}

//! "color", or its synonym "colour": a token colour's name or [r, g, b].
TrueColour ReadColour(const Json& object, const std::string& path) {
  const Json* color = Find(object, "color");
  const Json* colour = Find(object, "colour");
  if (color != nullptr && colour != nullptr) {
    Fail(Field(path, "colour"), "given along with \"color\"; the two are synonyms, keep one");
  }
  if (color == nullptr && colour == nullptr) {
    Fail(Field(path, "color"), Cat({"missing; give a colour name (", Joined(kColourNames), ") or [r, g, b]"}));
  }
  const std::string field = Field(path, color != nullptr ? "color" : "colour");
  const Json& value = color != nullptr ? *color : *colour;
  if (value.is_string()) return NamedColour(value.get<std::string>(), field);
  if (value.is_array()) return RgbColour(value, field);
  Fail(field, Cat({"must be a colour name or [r, g, b]; got ", Described(value)}));
}

SceneObject ReadObject(const Json& value, const std::string& path) {
  RequireObject(value, path, "an object");
  RequireKnownFields(value, path, kObjectFields, "an object");
  SceneObject object;
  if (const Json* name = Find(value, "name")) object.name = ReadString(*name, Field(path, "name"));
  object.shape = ReadShape(Required(value, path, "shape", "give \"block\" or \"ball\""), Field(path, "shape"));
  object.size = ReadSize(Required(value, path, "size", "give the edge or diameter in metres, e.g. 0.05"),
                         Field(path, "size"), object.shape);
  object.colour = ReadColour(value, path);
  object.mass = ReadNumber(Required(value, path, "mass", "give the mass in kilograms, e.g. 0.1"), Field(path, "mass"));
  object.position = ReadVector<2>(Required(value, path, "position", "give its centre on the table as [x, y], in metres"),
                                  Field(path, "position"), "[x, y]");
  if (const Json* velocity = Find(value, "velocity")) {
    object.velocity = ReadVector<3>(*velocity, Field(path, "velocity"), "[vx, vy, vz]");
  }
  return object;
}

//! An object without a name is called "<colour> <shape>", if no other object is (or would be).
void NameUnnamedObjects(std::vector<SceneObject>& objects) {
  std::vector<std::string> names;
  for (const SceneObject& object : objects) {
    names.push_back(object.name.empty() ? Cat({object.colour.name, " ", ShapeName(object.shape)}) : object.name);
  }
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (!objects[i].name.empty()) continue;
    const std::string path = Field(Index("objects", i), "name");
    if (objects[i].colour.name.empty()) Fail(path, "missing; an object with an [r, g, b] colour needs a name");
    for (std::size_t j = 0; j < objects.size(); ++j) {
      if (j == i || names[j] != names[i]) continue;
      Fail(path, Cat({"missing, and the default name ", Quoted(names[i]), " would also be the name of ",
                      Index("objects", j), "; give each a name"}));
    }
    objects[i].name = names[i];
  }
}

std::vector<SceneObject> ReadObjects(const Json& value) {
  if (!value.is_array()) Fail("objects", Cat({"must be an array of objects [{…}, …]; got ", Described(value)}));
  std::vector<SceneObject> objects;
  for (std::size_t i = 0; i < value.size(); ++i) objects.push_back(ReadObject(value[i], Index("objects", i)));
  NameUnnamedObjects(objects);
  return objects;
}

const ActionForm& FormNamed(std::span<const ActionForm> forms, const std::string& name, const std::string& path,
                            std::string_view actor) {
  const auto it = std::ranges::find(forms, name, &ActionForm::name);
  if (it != forms.end()) return *it;
  std::vector<std::string_view> names;
  for (const ActionForm& form : forms) names.push_back(form.name);
  Fail(path, Cat({"unknown action ", Quoted(name), "; the ", actor, "'s actions are ", Joined(names)}));
}

double ReadSeconds(const Json& action, const std::string& path) {
  return ReadNumber(Required(action, path, "seconds", "give how long it lasts, in seconds"), Field(path, "seconds"));
}

std::string ReadObjectName(const Json& action, const std::string& path) {
  return ReadString(Required(action, path, "object", "give the name of one of the scene's objects"),
                    Field(path, "object"));
}

Eigen::Vector3d ReadPoint(const Json& action, const std::string& path) {
  return ReadVector<3>(Required(action, path, "point", "give [x, y, z] in metres, in the table frame"),
                       Field(path, "point"), "[x, y, z]");
}

//! The fields that follow "action" and "at", as the action's kind takes them.
void ReadActionFields(const Json& value, const std::string& path, SceneAction& action) {
  switch (action.kind) {
    case Kind::kUserWait:
    case Kind::kRobotWait:
      action.seconds = ReadSeconds(value, path);
      return;
    case Kind::kPush:
    case Kind::kDrag: {
      action.object = ReadObjectName(value, path);
      const Eigen::Vector2d to = ReadVector<2>(
          Required(value, path, "to", "give where the object should end, [x, y] on the table"), Field(path, "to"),
          "[x, y]");
      action.point = {to.x(), to.y(), 0.0};
      const Json* speed = Find(value, "speed");
      const double default_speed = action.kind == Kind::kPush ? kDefaultPushSpeed : kDefaultDragSpeed;
      action.speed = speed != nullptr ? ReadNumber(*speed, Field(path, "speed")) : default_speed;
      return;
    }
    case Kind::kHover:
      action.point = ReadPoint(value, path);
      action.seconds = ReadSeconds(value, path);
      return;
    case Kind::kMoveSeat:
      action.seat = ReadNumber(Required(value, path, "seat", "give the new seat's y in metres, |y| ≤ 0.6"),
                               Field(path, "seat"));
      action.seconds = ReadSeconds(value, path);
      return;
    case Kind::kLookAt:
      action.point = ReadPoint(value, path);
      return;
    case Kind::kWeigh:
      action.object = ReadObjectName(value, path);
      return;
  }
}

//! An action without "at" starts with the one before it in its list (queued straight after it).
SceneAction ReadAction(const Json& value, const std::string& path, std::span<const ActionForm> forms,
                       std::string_view actor, double previous_at) {
  RequireObject(value, path, "an action");
  const std::string name = ReadString(Required(value, path, "action", "give the action's name, e.g. \"wait\""),
                                      Field(path, "action"));
  const ActionForm& form = FormNamed(forms, name, Field(path, "action"), actor);
  RequireKnownFields(value, path, form.fields, Cat({"\"", form.name, "\""}));
  SceneAction action;
  action.kind = form.kind;
  action.at = previous_at;
  if (const Json* at = Find(value, "at")) action.at = ReadNumber(*at, Field(path, "at"));
  ReadActionFields(value, path, action);
  if (const Json* amid = Find(value, "amid_commands")) {
    if (!amid->is_boolean()) Fail(Field(path, "amid_commands"), Cat({"must be true or false; got ", Described(*amid)}));
    action.amid_commands = amid->get<bool>();
  }
  return action;
}

void ReadActorScript(const Json& script, std::string_view actor, std::span<const ActionForm> forms,
                     std::vector<SceneAction>& actions) {
  const Json* list = Find(script, actor);
  if (list == nullptr) return;
  const std::string path = Field("script", actor);
  if (!list->is_array()) Fail(path, Cat({"must be an array of actions [{…}, …]; got ", Described(*list)}));
  double previous_at = 0.0;
  for (std::size_t i = 0; i < list->size(); ++i) {
    actions.push_back(ReadAction((*list)[i], Index(path, i), forms, actor, previous_at));
    previous_at = actions.back().at;
  }
}

//! A light's fields read over `base`: what the file leaves out stays as it was.
render::Light ReadLight(const Json& value, const std::string& path, std::span<const std::string_view> fields,
                        render::Light light) {
  RequireObject(value, path, "an object");
  RequireKnownFields(value, path, fields, Cat({"\"", path, "\""}));
  if (const Json* toward = Find(value, "toward")) light.toward_light_W = ReadVector<3>(*toward, Field(path, "toward"), "[x, y, z]");
  if (const Json* ambient = Find(value, "ambient")) light.ambient = ReadNumber(*ambient, Field(path, "ambient"));
  if (const Json* shadows = Find(value, "shadows")) {
    if (!shadows->is_boolean()) Fail(Field(path, "shadows"), Cat({"must be true or false; got ", Described(*shadows)}));
    light.casts_shadows = shadows->get<bool>();
  }
  if (const Json* softness = Find(value, "softness")) light.softness = ReadNumber(*softness, Field(path, "softness"));
  if (const Json* specular = Find(value, "specular")) light.specular = ReadNumber(*specular, Field(path, "specular"));
  if (const Json* shininess = Find(value, "shininess")) light.shininess = ReadNumber(*shininess, Field(path, "shininess"));
  if (const Json* colour = Find(value, "colour")) {
    const Eigen::Vector3d tint = ReadVector<3>(*colour, Field(path, "colour"), "[red, green, blue]");
    light.tint = {tint.x(), tint.y(), tint.z()};
  }
  return light;
}

//! Each change starts from the light before it.
std::vector<LightChange> ReadLightChanges(const Json& value, const render::Light& first) {
  if (!value.is_array()) Fail("light_changes", Cat({"must be an array of changes [{\"at\": …}, …]; got ", Described(value)}));
  if (value.size() > kMaxLightChanges) {
    Fail("light_changes", Cat({"has ", Num(value.size()), " changes; a scene holds at most ", Num(kMaxLightChanges)}));
  }
  std::vector<LightChange> changes;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string path = Index("light_changes", i);
    LightChange change;
    change.light = ReadLight(value[i], path, kLightChangeFields, changes.empty() ? first : changes.back().light);
    change.at = ReadNumber(Required(value[i], path, "at", "give the seconds from the start the change comes at"),
                           Field(path, "at"));
    changes.push_back(change);
  }
  return changes;
}

CameraDrift ReadCamera(const Json& value) {
  RequireObject(value, "camera", "an object");
  RequireKnownFields(value, "camera", kCameraFields, "\"camera\"");
  CameraDrift drift;
  if (const Json* exposure = Find(value, "exposure_drift")) drift.exposure = ReadNumber(*exposure, "camera.exposure_drift");
  if (const Json* balance = Find(value, "white_balance_drift")) {
    drift.white_balance = ReadNumber(*balance, "camera.white_balance_drift");
  }
  if (const Json* period = Find(value, "drift_period")) drift.period = ReadNumber(*period, "camera.drift_period");
  return drift;
}

std::vector<SceneAction> ReadScript(const Json& script) {
  RequireObject(script, "script", "an object");
  RequireKnownFields(script, "script", kScriptFields, "the script");
  std::vector<SceneAction> actions;
  ReadActorScript(script, "user", kUserForms, actions);
  ReadActorScript(script, "robot", kRobotForms, actions);
  return actions;
}

}  // namespace

Json ParsedJson(std::string_view text) {
  try {
    return Json::parse(text, DuplicateKeyCheck{});
  } catch (const Json::parse_error& e) {
    // nlohmann's own text after "… column N: " says what it expected.
    const std::string_view what = e.what();
    const std::size_t detail = what.find(": ");
    Fail("", Cat({"not valid JSON at ", LineAndColumn(text, e.byte), ": ",
                  detail == std::string_view::npos ? what : what.substr(detail + 2)}));
  } catch (const Json::out_of_range& e) {
    Fail("", Cat({"a number is out of range (", WithoutExceptionId(e.what()),
                  "); every number must be finite, in metres, kilograms and seconds"}));
  }
}

Scene ReadScene(const Json& root, std::string_view default_name) {
  if (!root.is_object()) Fail("", Cat({"a scene file holds one JSON object {…}; got ", Described(root)}));
  RequireKnownFields(root, "", kSceneFields, "a scene");
  Scene scene;
  const Json* name = Find(root, "name");
  scene.name = name != nullptr ? ReadString(*name, "name") : std::string(default_name);
  if (const Json* description = Find(root, "description")) scene.description = ReadString(*description, "description");
  if (const Json* seconds = Find(root, "seconds")) scene.seconds = ReadNumber(*seconds, "seconds");
  if (const Json* user = Find(root, "user")) {
    RequireObject(*user, "user", "an object");
    RequireKnownFields(*user, "user", kUserFields, "\"user\"");
    if (const Json* seat = Find(*user, "seat")) scene.seat = ReadNumber(*seat, "user.seat");
  }
  if (const Json* robot = Find(root, "robot")) {
    RequireObject(*robot, "robot", "an object");
    RequireKnownFields(*robot, "robot", kRobotFields, "\"robot\"");
    if (const Json* look = Find(*robot, "look_at")) scene.look_at = ReadVector<3>(*look, "robot.look_at", "[x, y, z]");
  }
  if (const Json* light = Find(root, "light")) scene.light = ReadLight(*light, "light", kLightFields, RoomLight());
  if (const Json* changes = Find(root, "light_changes")) scene.light_changes = ReadLightChanges(*changes, scene.light);
  if (const Json* camera = Find(root, "camera")) scene.camera_drift = ReadCamera(*camera);
  scene.objects = ReadObjects(Required(root, "", "objects", "give the objects on the table as an array, maybe []"));
  if (const Json* script = Find(root, "script")) scene.actions = ReadScript(*script);
  return scene;
}

}  // namespace simrip::scene_format
