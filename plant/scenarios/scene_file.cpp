// SimRip — scene files: a Scene read from JSON with every field checked, and written back.
// Reading and checking throw a Failure internally (one per file, the first found), which the
// public functions turn into their SceneError.
#include "plant/scenarios/scene_file.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <fstream>
#include <initializer_list>
#include <set>
#include <span>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "plant/scenarios/layout.hpp"
#include "robot/inverse_kinematics.hpp"

namespace simrip {
namespace {

// Ordered, so a written scene keeps its fields in a readable order and the first unknown
// field reported is the first one in the file.
using Json = nlohmann::ordered_json;
using Kind = SceneAction::Kind;

constexpr double kTableHalfX = 0.45;
constexpr double kTableHalfY = 0.6;
constexpr double kMaxSeat = 0.6;
constexpr double kMaxSceneSeconds = 100000.0;
constexpr double kMinSize = 0.01;
constexpr double kMaxSize = 0.2;
constexpr double kMaxMass = 5.0;
constexpr double kMaxLaunchSpeed = 5.0;
constexpr double kMaxHandSpeed = 2.0;
constexpr double kMinHandMove = 0.01;     //!< m a push or drag must move its object
constexpr double kMaxSlantDegrees = 5.0;  //!< how far off an axis a push or drag may run
constexpr double kMaxActionSeconds = 1000.0;
constexpr double kPointBoxHalf = 1.5;  //!< |x|, |y| of a point to look at or hover over
constexpr double kPointBoxTop = 1.5;   //!< its z runs from the table top to this
constexpr double kDefaultPushSpeed = 0.35;
constexpr double kDefaultDragSpeed = 0.15;
constexpr std::size_t kMaxObjects = 64;
constexpr std::size_t kMaxActions = 256;
constexpr std::size_t kMaxNameLength = 100;
constexpr std::size_t kMaxDescriptionLength = 500;
constexpr std::size_t kQuotedTextLimit = 40;  //!< characters of a file's text echoed in a reason
constexpr std::size_t kListedNamesLimit = 8;  //!< object names listed when a script names none of them

constexpr std::array<std::string_view, 5> kColourNames{"red", "green", "blue", "yellow", "purple"};

constexpr std::string_view kSceneFields[] = {"name", "description", "seconds", "user", "robot", "objects", "script"};
constexpr std::string_view kUserFields[] = {"seat"};
constexpr std::string_view kRobotFields[] = {"look_at"};
constexpr std::string_view kScriptFields[] = {"user", "robot"};
constexpr std::string_view kObjectFields[] = {"name", "shape", "size", "color", "colour", "mass", "position",
                                              "velocity"};
constexpr std::string_view kWaitFields[] = {"action", "at", "seconds"};
constexpr std::string_view kMoveObjectFields[] = {"action", "at", "object", "to", "speed"};
constexpr std::string_view kHoverFields[] = {"action", "at", "point", "seconds"};
constexpr std::string_view kMoveSeatFields[] = {"action", "at", "seat", "seconds"};
constexpr std::string_view kLookAtFields[] = {"action", "at", "point"};
constexpr std::string_view kWeighFields[] = {"action", "at", "object"};

//! One action as the file spells it: its name in an actor's list and the fields it takes.
struct ActionForm {
  std::string_view name;
  Kind kind;
  std::span<const std::string_view> fields;
};
constexpr ActionForm kUserForms[] = {{"wait", Kind::kUserWait, kWaitFields},
                                     {"push", Kind::kPush, kMoveObjectFields},
                                     {"drag", Kind::kDrag, kMoveObjectFields},
                                     {"hover", Kind::kHover, kHoverFields},
                                     {"move_seat", Kind::kMoveSeat, kMoveSeatFields}};
constexpr ActionForm kRobotForms[] = {{"wait", Kind::kRobotWait, kWaitFields},
                                      {"look_at", Kind::kLookAt, kLookAtFields},
                                      {"weigh", Kind::kWeigh, kWeighFields}};

struct Failure {
  SceneError error;
};

[[noreturn]] void Fail(std::string field, std::string reason) {
  throw Failure{{std::move(field), std::move(reason)}};
}

// Appends the parts: messages are built this way, not as "literal" + std::string chains,
// which GCC 12 warns about falsely (-Wrestrict).
std::string Cat(std::initializer_list<std::string_view> parts) {
  std::string text;
  for (std::string_view part : parts) text += part;
  return text;
}

//! Six significant digits: exact for the numbers people write, short for computed ones.
std::string Num(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                    std::chars_format::general, 6);
  return {buffer.data(), result.ptr};
}

std::string Num(std::size_t value) { return std::to_string(value); }

//! At most kQuotedTextLimit bytes of `text`, cut between UTF-8 characters, "…" marking a cut.
std::string Shortened(std::string_view text) {
  if (text.size() <= kQuotedTextLimit) return std::string(text);
  std::size_t end = kQuotedTextLimit;
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;  // a continuation byte
  return Cat({text.substr(0, end), "…"});
}

std::string Quoted(std::string_view text) { return Cat({"'", Shortened(text), "'"}); }

std::string Joined(std::span<const std::string_view> names) {
  std::string text;
  for (std::string_view name : names) {
    if (!text.empty()) text += ", ";
    text += name;
  }
  return text;
}

std::string Point(const Eigen::Vector3d& p) { return Cat({"(", Num(p.x()), ", ", Num(p.y()), ", ", Num(p.z()), ")"}); }

std::string Field(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : Cat({path, ".", key});
}

std::string Index(std::string_view path, std::size_t i) { return Cat({path, "[", Num(i), "]"}); }

// ---------------------------------------------------------------------------------------
// Reading the JSON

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

std::string_view ShapeName(PlantShape shape) { return shape == PlantShape::kBall ? "ball" : "block"; }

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

std::vector<SceneAction> ReadScript(const Json& script) {
  RequireObject(script, "script", "an object");
  RequireKnownFields(script, "script", kScriptFields, "the script");
  std::vector<SceneAction> actions;
  ReadActorScript(script, "user", kUserForms, actions);
  ReadActorScript(script, "robot", kRobotForms, actions);
  return actions;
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
  scene.objects = ReadObjects(Required(root, "", "objects", "give the objects on the table as an array, maybe []"));
  if (const Json* script = Find(root, "script")) scene.actions = ReadScript(*script);
  return scene;
}

// ---------------------------------------------------------------------------------------
// Checking the Scene

void CheckFinite(double value, const std::string& path) {
  if (!std::isfinite(value)) Fail(path, "must be a finite number");
}

template <typename Derived>
void CheckFinite(const Eigen::MatrixBase<Derived>& value, const std::string& path) {
  if (!value.allFinite()) Fail(path, "must be finite numbers");
}

void CheckName(const std::string& name, const std::string& path) {
  if (name.empty()) Fail(path, "is empty; give a name");
  if (name.size() > kMaxNameLength) {
    Fail(path, Cat({Quoted(name), " is longer than ", Num(kMaxNameLength), " bytes; give a shorter one"}));
  }
  if (name.find('\n') != std::string::npos) Fail(path, "has a line break; a name is one line");
}

void CheckDescription(const std::string& description) {
  if (description.size() > kMaxDescriptionLength) {
    Fail("description", Cat({"is longer than ", Num(kMaxDescriptionLength), " bytes; keep it to one line"}));
  }
  if (description.find('\n') != std::string::npos) Fail("description", "has a line break; keep it to one line");
}

void CheckSceneSeconds(double seconds) {
  CheckFinite(seconds, "seconds");
  if (seconds <= 0.0 || seconds > kMaxSceneSeconds) {
    Fail("seconds", Cat({Num(seconds), " is not a usable episode length; give more than 0 and at most ",
                         Num(kMaxSceneSeconds), " seconds"}));
  }
}

void CheckSeat(double seat, const std::string& path) {
  CheckFinite(seat, path);
  if (std::abs(seat) > kMaxSeat) {
    Fail(path, Cat({"seat ", Num(seat), " m is past the end of the far side; give a y with |y| ≤ ", Num(kMaxSeat)}));
  }
}

void CheckPointInBox(const Eigen::Vector3d& point, const std::string& path) {
  CheckFinite(point, path);
  const bool inside = std::abs(point.x()) <= kPointBoxHalf && std::abs(point.y()) <= kPointBoxHalf &&
                      point.z() >= 0.0 && point.z() <= kPointBoxTop;
  if (!inside) {
    Fail(path, Cat({Point(point), " is outside |x| ≤ ", Num(kPointBoxHalf), ", |y| ≤ ", Num(kPointBoxHalf), ", 0 ≤ z ≤ ",
                    Num(kPointBoxTop), " m; pick a point on or near the table"}));
  }
}

void CheckLookAt(const Eigen::Vector3d& point, const std::string& path) {
  CheckPointInBox(point, path);
  if (!SolveLookAt(ArmModel::Ripley(), point, JointVector::Zero()).ok()) {
    Fail(path, Cat({"the arm cannot turn its camera to ", Point(point), "; pick another point"}));
  }
}

void CheckSize(const SceneObject& object, const std::string& path) {
  CheckFinite(object.size, path);
  const bool ball = object.shape == PlantShape::kBall;
  if (ball && (object.size.y() != object.size.x() || object.size.z() != object.size.x())) {
    Fail(path, "a ball's size must be its diameter three times over");
  }
  const std::string_view what = ball ? "diameter" : "edge";
  for (const double edge : object.size) {
    if (edge < kMinSize || edge > kMaxSize) {
      Fail(path, Cat({what, " ", Num(edge), " m is outside ", Num(kMinSize), "..", Num(kMaxSize), " m; give a size in that range"}));
    }
  }
}

void CheckColour(const TrueColour& colour, const std::string& path) {
  if (colour.name.empty()) return;
  if (std::ranges::find(kColourNames, colour.name) == kColourNames.end()) {
    Fail(path, Cat({"unknown colour ", Quoted(colour.name), "; use ", Joined(kColourNames), " or [r, g, b] (no name)"}));
  }
  if (TokenColour(colour.name).rgb != colour.rgb) {
    Fail(path, Cat({"named ", Quoted(colour.name), " but its RGB is not that token colour's; give the name or the RGB"}));
  }
}

void CheckMass(double mass, const std::string& path) {
  CheckFinite(mass, path);
  if (mass < 0.0) Fail(path, Cat({"is negative (", Num(mass), " kg); give a mass above 0, e.g. 0.1"}));
  if (mass == 0.0) Fail(path, "is zero; give a mass above 0 kg, e.g. 0.1");
  if (mass > kMaxMass) Fail(path, Cat({Num(mass), " kg is more than ", Num(kMaxMass), " kg; give a lighter object"}));
}

void CheckVelocity(const Eigen::Vector3d& velocity, const std::string& path) {
  CheckFinite(velocity, path);
  if (velocity.norm() > kMaxLaunchSpeed) {
    Fail(path, Cat({"speed ", Num(velocity.norm()), " m/s is more than ", Num(kMaxLaunchSpeed), " m/s; launch it slower"}));
  }
}

//! What an object covers of the table top, seen from above: a circle or an axis-aligned box.
struct Footprint {
  Eigen::Vector2d centre;
  Eigen::Vector2d half;  //!< half extents; a circle's radius twice
  bool round = false;
};

Footprint FootprintOf(const SceneObject& object) {
  return {object.position, object.size.head<2>() / 2.0, object.shape == PlantShape::kBall};
}

bool CircleOverlapsBox(const Footprint& circle, const Footprint& box) {
  const Eigen::Vector2d nearest = circle.centre.cwiseMax(box.centre - box.half).cwiseMin(box.centre + box.half);
  return (nearest - circle.centre).norm() < circle.half.x();
}

// Touching is not overlapping: objects may be laid edge to edge.
bool Overlap(const Footprint& a, const Footprint& b) {
  if (a.round && b.round) return (a.centre - b.centre).norm() < a.half.x() + b.half.x();
  if (a.round) return CircleOverlapsBox(a, b);
  if (b.round) return CircleOverlapsBox(b, a);
  const Eigen::Vector2d gap = (a.centre - b.centre).cwiseAbs() - (a.half + b.half);
  return gap.x() < 0.0 && gap.y() < 0.0;
}

void CheckOnTable(const SceneObject& object, const std::string& path) {
  CheckFinite(object.position, path);
  const Footprint f = FootprintOf(object);
  const Eigen::Vector2d low = f.centre - f.half, high = f.centre + f.half;
  if (low.x() >= -kTableHalfX && high.x() <= kTableHalfX && low.y() >= -kTableHalfY && high.y() <= kTableHalfY) return;
  Fail(path, Cat({Quoted(object.name), " reaches past the table's edge (it covers x ", Num(low.x()), "..",
                  Num(high.x()), ", y ", Num(low.y()), "..", Num(high.y()), "; the top spans |x| ≤ ", Num(kTableHalfX),
                  ", |y| ≤ ", Num(kTableHalfY), "); move it inward"}));
}

void CheckObject(const SceneObject& object, const std::string& path) {
  CheckName(object.name, Field(path, "name"));
  CheckSize(object, Field(path, "size"));
  CheckColour(object.colour, Field(path, "color"));
  CheckMass(object.mass, Field(path, "mass"));
  CheckOnTable(object, Field(path, "position"));
  CheckVelocity(object.velocity, Field(path, "velocity"));
}

std::string Labelled(const std::vector<SceneObject>& objects, std::size_t i) {
  return Cat({Index("objects", i), " (", Quoted(objects[i].name), ")"});
}

//! Each object against those before it: names unique, footprints apart.
void CheckObjectsApart(const std::vector<SceneObject>& objects) {
  for (std::size_t i = 0; i < objects.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (objects[i].name == objects[j].name) {
        Fail(Field(Index("objects", i), "name"), Cat({Quoted(objects[i].name), " is also the name of ",
                                                      Index("objects", j), "; give each object its own name"}));
      }
      if (Overlap(FootprintOf(objects[i]), FootprintOf(objects[j]))) {
        Fail(Field(Index("objects", i), "position"),
             Cat({Labelled(objects, i), " overlaps ", Labelled(objects, j), "; move them apart"}));
      }
    }
  }
}

void CheckObjects(const std::vector<SceneObject>& objects) {
  if (objects.size() > kMaxObjects) {
    Fail("objects", Cat({"has ", Num(objects.size()), " objects; a scene holds at most ", Num(kMaxObjects)}));
  }
  for (std::size_t i = 0; i < objects.size(); ++i) CheckObject(objects[i], Index("objects", i));
  CheckObjectsApart(objects);
}

void CheckActionSeconds(double seconds, const std::string& path) {
  CheckFinite(seconds, path);
  if (seconds <= 0.0 || seconds > kMaxActionSeconds) {
    Fail(path, Cat({Num(seconds), " is not a usable duration; give more than 0 and at most ", Num(kMaxActionSeconds),
                    " seconds"}));
  }
}

void CheckObjectNamed(const Scene& scene, const std::string& name, const std::string& path) {
  if (std::ranges::find(scene.objects, name, &SceneObject::name) != scene.objects.end()) return;
  std::string names;
  for (std::size_t i = 0; i < scene.objects.size() && i < kListedNamesLimit; ++i) {
    names += Cat({i == 0 ? "" : ", ", Quoted(scene.objects[i].name)});
  }
  if (scene.objects.size() > kListedNamesLimit) names += ", …";
  Fail(path, Cat({"no object is named ", Quoted(name), "; the scene's objects are ", names.empty() ? "none" : names}));
}

void CheckTarget(const Eigen::Vector3d& to, const std::string& path) {
  CheckFinite(to, path);
  if (to.z() != 0.0) Fail(path, "must lie on the table top (z = 0)");
  if (std::abs(to.x()) > kTableHalfX || std::abs(to.y()) > kTableHalfY) {
    Fail(path, Cat({"[", Num(to.x()), ", ", Num(to.y()), "] is off the table; give |x| ≤ ", Num(kTableHalfX),
                    ", |y| ≤ ", Num(kTableHalfY)}));
  }
}

//! The hand moves an object reliably only straight along x or y: on a slanted line the contact's
//! friction, acting along x and y apart, lets the object slip out sideways (0.14-0.18 m off
//! at 45°). So a push or a drag must run within kMaxSlantDegrees of an axis.
void CheckAlongAnAxis(const Scene& scene, const SceneAction& action, const std::string& path) {
  const SceneObject& object = *std::ranges::find(scene.objects, action.object, &SceneObject::name);
  const Eigen::Vector2d move = action.point.head<2>() - object.position;
  const std::string start = Cat({"[", Num(object.position.x()), ", ", Num(object.position.y()), "]"});
  if (move.norm() < kMinHandMove) {
    Fail(path, Cat({"is within ", Num(kMinHandMove), " m of the object, which starts at ", start,
                    "; give a point further along x or y"}));
  }
  const double slant = std::atan2(move.cwiseAbs().minCoeff(), move.cwiseAbs().maxCoeff()) * 180.0 / std::numbers::pi;
  if (slant > kMaxSlantDegrees) {
    const bool along_x = std::abs(move.x()) >= std::abs(move.y());
    const Eigen::Vector2d straight = along_x ? Eigen::Vector2d(action.point.x(), object.position.y())
                                             : Eigen::Vector2d(object.position.x(), action.point.y());
    Fail(path, Cat({"runs ", Num(std::round(slant)), "° off the table's axes from the object at ", start,
                    "; the hand moves objects reliably only along x or y (within ", Num(kMaxSlantDegrees),
                    "°), so give e.g. [", Num(straight.x()), ", ", Num(straight.y()), "]"}));
  }
}

void CheckHandSpeed(double speed, const std::string& path) {
  CheckFinite(speed, path);
  if (speed <= 0.0 || speed > kMaxHandSpeed) {
    Fail(path, Cat({Num(speed), " m/s is not a usable hand speed; give more than 0 and at most ", Num(kMaxHandSpeed),
                    " m/s"}));
  }
}

void CheckActionFields(const Scene& scene, const SceneAction& action, const std::string& path) {
  switch (action.kind) {
    case Kind::kUserWait:
    case Kind::kRobotWait:
      CheckActionSeconds(action.seconds, Field(path, "seconds"));
      return;
    case Kind::kPush:
    case Kind::kDrag:
      CheckObjectNamed(scene, action.object, Field(path, "object"));
      CheckTarget(action.point, Field(path, "to"));
      CheckHandSpeed(action.speed, Field(path, "speed"));
      CheckAlongAnAxis(scene, action, Field(path, "to"));
      return;
    case Kind::kHover:
      CheckPointInBox(action.point, Field(path, "point"));
      CheckActionSeconds(action.seconds, Field(path, "seconds"));
      return;
    case Kind::kMoveSeat:
      CheckSeat(action.seat, Field(path, "seat"));
      CheckActionSeconds(action.seconds, Field(path, "seconds"));
      return;
    case Kind::kLookAt:
      CheckLookAt(action.point, Field(path, "point"));
      return;
    case Kind::kWeigh:
      CheckObjectNamed(scene, action.object, Field(path, "object"));
      return;
  }
}

void CheckStart(const Scene& scene, double at, double previous_at, std::string_view actor, const std::string& path) {
  CheckFinite(at, path);
  if (at < 0.0) Fail(path, Cat({Num(at), " is negative; give seconds from the start, 0 or more"}));
  if (at > scene.seconds) {
    Fail(path, Cat({Num(at), " is past the episode's end (", Num(scene.seconds),
                    " s); start it earlier or raise the scene's \"seconds\""}));
  }
  if (at < previous_at) {
    Fail(path, Cat({Num(at), " is before the previous ", actor, " action's (", Num(previous_at), "); list the ", actor,
                    "'s actions in time order"}));
  }
}

void CheckScript(const Scene& scene) {
  if (scene.actions.size() > kMaxActions) {
    Fail("script", Cat({"has ", Num(scene.actions.size()), " actions; a script holds at most ", Num(kMaxActions)}));
  }
  std::size_t user_count = 0, robot_count = 0;
  double user_at = 0.0, robot_at = 0.0;
  for (const SceneAction& action : scene.actions) {
    const bool user = IsUserAction(action.kind);
    const std::string_view actor = user ? "user" : "robot";
    const std::string path = Index(Field("script", actor), user ? user_count++ : robot_count++);
    double& previous_at = user ? user_at : robot_at;
    CheckStart(scene, action.at, previous_at, actor, Field(path, "at"));
    previous_at = action.at;
    CheckActionFields(scene, action, path);
  }
}

void CheckScene(const Scene& scene) {
  CheckName(scene.name, "name");
  CheckDescription(scene.description);
  CheckSceneSeconds(scene.seconds);
  CheckSeat(scene.seat, "user.seat");
  CheckLookAt(scene.look_at, "robot.look_at");
  CheckObjects(scene.objects);
  CheckScript(scene);
}

// ---------------------------------------------------------------------------------------
// Writing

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

}  // namespace

std::expected<Scene, SceneError> ParseScene(std::string_view json_text, std::string_view default_name) {
  try {
    Scene scene = ReadScene(ParsedJson(json_text), default_name);
    CheckScene(scene);
    return scene;
  } catch (const Failure& failure) {
    return std::unexpected(failure.error);
  }
}

namespace {

std::expected<std::string, SceneError> ReadSceneText(const std::filesystem::path& path) {
  const std::string file = Cat({"'", path.string(), "'"});  // whole: a path cut short names no file
  std::error_code error;
  if (!std::filesystem::exists(path, error)) {
    return std::unexpected(SceneError{"", Cat({"no scene file ", file, "; check the path"})});
  }
  if (std::filesystem::is_directory(path, error)) {
    return std::unexpected(SceneError{"", Cat({file, " is a directory; give a scene file (.json)"})});
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::unexpected(SceneError{"", Cat({"cannot open ", file, "; check that it is readable"})});
  // One byte past the limit tells a file at the limit from a larger one, whatever its kind.
  std::string text(kMaxSceneFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) return std::unexpected(SceneError{"", Cat({"reading ", file, " failed"})});
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxSceneFileBytes) {
    return std::unexpected(SceneError{"", Cat({file, " is larger than ", Num(kMaxSceneFileBytes),
                                               " bytes; a scene file must be smaller"})});
  }
  return text;
}

}  // namespace

std::expected<Scene, SceneError> LoadSceneFile(const std::filesystem::path& path) {
  const std::expected<std::string, SceneError> text = ReadSceneText(path);
  if (!text) return std::unexpected(text.error());
  return ParseScene(*text, path.stem().string());
}

std::string SceneToJson(const Scene& scene) {
  Json json = {{"name", scene.name}};
  if (!scene.description.empty()) json["description"] = scene.description;
  json["seconds"] = scene.seconds;
  json["user"] = {{"seat", scene.seat}};
  json["robot"] = {{"look_at", PointJson(scene.look_at)}};
  json["objects"] = Json::array();
  for (const SceneObject& object : scene.objects) json["objects"].push_back(ObjectJson(object));
  if (!scene.actions.empty()) json["script"] = ScriptJson(scene.actions);
  return json.dump(2);
}

std::optional<SceneError> ValidateScene(const Scene& scene) {
  try {
    CheckScene(scene);
  } catch (const Failure& failure) {
    return failure.error;
  }
  return std::nullopt;
}

}  // namespace simrip
