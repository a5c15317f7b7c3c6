// SimRip — checking a Scene, read from a file or built in code: on the table, apart, of sane
// size and mass, points the robot can face, script actions that name real objects in time order.
#include "plant/scenarios/scene_format.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "plant/scenarios/layout.hpp"
#include "robot/inverse_kinematics.hpp"

namespace simrip::scene_format {
namespace {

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

void CheckLight(const render::Light& light, const std::string& path) {
  const Eigen::Vector3d& toward = light.toward_light_W;
  if (!toward.allFinite()) Fail(Field(path, "toward"), "must be finite numbers");
  // The table is lit from above it; a light at the horizon or below would leave it dark.
  if (!(toward.norm() > 0.0) || !(toward.z() >= 0.1 * toward.norm())) {
    Fail(Field(path, "toward"),
         Cat({Point(toward), " does not point above the table; give a direction more than 5° up, e.g. [0.3, 0.4, 1]"}));
  }
  if (!(light.ambient >= 0.0 && light.ambient <= 1.0)) {
    Fail(Field(path, "ambient"), Cat({Num(light.ambient), " is not a share of the light; give 0 to 1"}));
  }
  if (!(light.softness >= 0.0 && light.softness <= render::kMaxSoftness)) {
    Fail(Field(path, "softness"), Cat({Num(light.softness), " is not the light's angular radius; give 0 (hard shadows) to ",
                                       Num(render::kMaxSoftness), " radians"}));
  }
  if (!(light.specular >= 0.0 && light.specular <= 1.0)) {
    Fail(Field(path, "specular"), Cat({Num(light.specular), " is not a highlight's strength; give 0 (none) to 1"}));
  }
  if (!(light.shininess >= render::kMinShininess && light.shininess <= render::kMaxShininess)) {
    Fail(Field(path, "shininess"), Cat({Num(light.shininess), " is not an exponent the highlight can take; give ",
                                        Num(render::kMinShininess), " (broad) to ", Num(render::kMaxShininess),
                                        " (a pinpoint)"}));
  }
  for (const double channel : light.tint) {
    if (!(channel >= 0.0 && channel <= 1.0)) {
      Fail(Field(path, "colour"), Cat({Num(channel), " is not a share of white light; give each of red, green and blue 0 to 1"}));
    }
  }
}

void CheckLightChanges(const Scene& scene) {
  double previous_at = 0.0;
  for (std::size_t i = 0; i < scene.light_changes.size(); ++i) {
    const std::string path = Index("light_changes", i);
    const double at = scene.light_changes[i].at;
    if (!(at > previous_at && at <= scene.seconds)) {
      Fail(Field(path, "at"), Cat({Num(at), " is not after the change before it (", Num(previous_at),
                                   " s) and within the episode (", Num(scene.seconds), " s); list the changes in time order"}));
    }
    previous_at = at;
    CheckLight(scene.light_changes[i].light, path);
  }
}

void CheckCameraDrift(const CameraDrift& drift) {
  if (!(drift.exposure >= 0.0 && drift.exposure <= kMaxDrift)) {
    Fail("camera.exposure_drift", Cat({Num(drift.exposure), " is not a share the exposure can wander by; give 0 to ", Num(kMaxDrift)}));
  }
  if (!(drift.white_balance >= 0.0 && drift.white_balance <= kMaxDrift)) {
    Fail("camera.white_balance_drift",
         Cat({Num(drift.white_balance), " is not a share the white balance can wander by; give 0 to ", Num(kMaxDrift)}));
  }
  if (!(drift.period >= 1.0 && drift.period <= 3600.0)) {
    Fail("camera.drift_period", Cat({Num(drift.period), " s is not a drift's period; give 1 to 3600 s"}));
  }
}

void CheckLookAt(const Eigen::Vector3d& point, const std::string& path) {
  CheckPointInBox(point, path);
  if (!SolveLookAt(ArmModel::Ripley(), point, JointVector::Zero()).ok()) {
    Fail(path, Cat({"the arm cannot turn its camera to ", Point(point), "; pick another point"}));
  }
}

//! A weigh grasps its object from above where the scene places it, so the arm must reach
//! down to it there.
void CheckGraspableFromAbove(const Scene& scene, const std::string& name, const std::string& path) {
  const SceneObject& object = *std::ranges::find(scene.objects, name, &SceneObject::name);
  const Eigen::Vector3d centre(object.position.x(), object.position.y(), object.size.z() / 2.0);
  const IkResult reach = SolveReach(ArmModel::Ripley(), {centre, Eigen::Vector3d(0, 0, -1), std::nullopt}, JointVector::Zero());
  if (reach.ok()) return;
  Fail(path, Cat({"the arm cannot grasp ", Quoted(name), " from above where it starts, at [", Num(object.position.x()), ", ",
                  Num(object.position.y()), "] (", DescribeFailure(reach), "); place it within x ", Num(kWorkspaceXMin),
                  "..", Num(kWorkspaceXMax), ", |y| ≤ ", Num(kWorkspaceHalfY)}));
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

//! A drag ends on the table; a push may end up to kPushOffReach past its edge, pushing the object off.
void CheckTarget(const Eigen::Vector3d& to, Kind kind, const std::string& path) {
  CheckFinite(to, path);
  if (to.z() != 0.0) Fail(path, "must lie on the table top (z = 0)");
  const bool push = kind == Kind::kPush;
  const double beyond = push ? kPushOffReach : 0.0;
  if (std::abs(to.x()) <= kTableHalfX + beyond && std::abs(to.y()) <= kTableHalfY + beyond) return;
  const std::string at = Cat({"[", Num(to.x()), ", ", Num(to.y()), "]"});
  const std::string limits = Cat({"|x| ≤ ", Num(kTableHalfX + beyond), ", |y| ≤ ", Num(kTableHalfY + beyond)});
  if (push) Fail(path, Cat({at, " is too far off the table; a push ends at most ", Num(kPushOffReach), " m past its edge: give ", limits}));
  Fail(path, Cat({at, " is off the table; give ", limits}));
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
      CheckTarget(action.point, action.kind, Field(path, "to"));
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
      CheckGraspableFromAbove(scene, action.object, Field(path, "object"));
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

}  // namespace

void CheckScene(const Scene& scene) {
  CheckName(scene.name, "name");
  CheckDescription(scene.description);
  CheckSceneSeconds(scene.seconds);
  CheckSeat(scene.seat, "user.seat");
  CheckLookAt(scene.look_at, "robot.look_at");
  CheckLight(scene.light, "light");
  CheckLightChanges(scene);
  CheckCameraDrift(scene.camera_drift);
  CheckObjects(scene.objects);
  CheckScript(scene);
}

}  // namespace simrip::scene_format
