// SimRip — planning commands: one gripper, so whatever is held is put down before the robot
// grasps or weighs something else; placements named as /v1/commands takes them, whose
// geometry the robot works out; "under" as three puts.
#include "clients/language/planner.hpp"

#include <cmath>

namespace simrip::language {
namespace {

using nlohmann::json;

//! How high "pick up" and "lift" raise the object: clear of its neighbours.
constexpr double kLiftHeight = 0.1;
//! "give me X" carries X toward the user's head up to here: the arm puts down from above as
//! far as x = 0.20 m in W, 0.25 m past the table's middle line; 2 cm short of it leaves room.
constexpr double kReachX = 0.18;

const ObjectRecord& Find(const PlanningScene& scene, const std::string& id) {
  for (const ObjectRecord& o : scene.objects) {
    if (o.id == id) return o;
  }
  throw std::out_of_range("no object " + id + " in the planning scene");
}

std::string MannerName(Manner manner) {
  switch (manner) {
    case Manner::kSlowly: return "slow";
    case Manner::kQuickly: return "fast";
    case Manner::kNormal: break;
  }
  return "normal";
}

//! Plans steps while tracking what the gripper holds and where each object will be.
class StepWriter {
 public:
  explicit StepWriter(const PlanningScene& scene) : scene_(scene), held_(scene.held) {}

  void Add(json command, std::string why, Manner manner, bool optional = false) {
    if (manner != Manner::kNormal) command["manner"] = MannerName(manner);
    steps_.push_back({std::move(command), std::move(why), optional});
  }
  //! Before the hand goes to `id`: a look at it, unless the camera saw it last and the arm has
  //! not moved since. The head camera rides on the arm, so after a reach or a weighing the
  //! objects are out of view and their beliefs can be a few centimetres stale.
  void LookBeforeReaching(const std::string& id, Manner manner) {
    const bool seen = !arm_moved_ && Find(scene_, id).status == "visible";
    if (!seen) Add({{"action", "look_at"}, {"object", id}}, "look at " + id + " to see where it is now", manner, true);
    arm_moved_ = true;
  }
  //! Puts down what the gripper holds, unless it is `keep`.
  void FreeGripper(Manner manner, const std::string& keep = {}) {
    if (!held_ || *held_ == keep) return;
    const ObjectRecord& held = Find(scene_, *held_);
    Add({{"action", "put"}, {"place", {held.position[0], held.position[1], 0.0}}}, "put down " + *held_ + " first", manner);
    held_.reset();
    arm_moved_ = true;
  }
  void Hold(const std::string& id, Manner manner, const std::string& why) {
    if (held_ == id) return;
    FreeGripper(manner);
    LookBeforeReaching(id, manner);
    Add({{"action", "grasp"}, {"object", id}}, why, manner);
    Add({{"action", "lift"}, {"object", id}, {"height", kLiftHeight}}, why, manner);
    held_ = id;
  }
  void Released() { held_.reset(); }
  const std::optional<std::string>& held() const { return held_; }
  std::vector<PlanStep> Take() { return std::move(steps_); }

 private:
  const PlanningScene& scene_;
  std::optional<std::string> held_;
  bool arm_moved_ = false;
  std::vector<PlanStep> steps_;
};

json PlacePoint(double x, double y) { return json::array({x, y, 0.0}); }

//! The /v1/commands field of a placement relative to other objects (docs/PLACEMENT.md); under
//! is planned as several puts.
std::string PlacementField(PutRelation put) {
  switch (put) {
    case PutRelation::kOn: return "on";
    case PutRelation::kNextTo: return "next_to";
    case PutRelation::kBehind: return "behind";
    case PutRelation::kInFrontOf: return "in_front_of";
    case PutRelation::kBetween: return "between";
    case PutRelation::kAwayFrom: return "away_from";
    case PutRelation::kLeftOf: return "left_of";
    case PutRelation::kRightOf: return "right_of";
    case PutRelation::kOtherSideOf: return "other_side_of";
    case PutRelation::kUnder: break;
  }
  throw std::logic_error("under is not a placement of /v1/commands");
}

//! "put X under Y": Y set aside, X put where Y was, Y put back on X. Refused when the pile
//! would not stand: nothing stays on top of a ball.
std::expected<void, std::string> PlanUnder(const std::string& id, const std::string& top, const PlanningScene& scene,
                                           Manner manner, StepWriter& out) {
  const ObjectRecord& object = Find(scene, id);
  if (object.shape == "ball") {
    return std::unexpected("I cannot put " + id + " under " + top + ": " + id + " is a ball, and nothing stays on top of a ball.");
  }
  const ObjectRecord& was = Find(scene, top);
  out.Hold(top, manner, "take " + top + " off its place");
  out.Add({{"action", "put"}, {"object", top}, {"away_from", id}}, "set " + top + " aside", manner);
  out.Released();
  out.Hold(id, manner, "pick up " + id + " to go under " + top);
  out.Add({{"action", "put"}, {"object", id}, {"place", PlacePoint(was.position[0], was.position[1])}},
          "put " + id + " where " + top + " was", manner);
  out.Released();
  out.Hold(top, manner, "pick " + top + " up again");
  out.Add({{"action", "put"}, {"object", top}, {"on", id}}, "put " + top + " back on " + id, manner);
  out.Released();
  return {};
}

std::expected<void, std::string> PlanOne(const GroundedAction& a, const std::string& id, const PlanningScene& scene,
                                         StepWriter& out) {
  const Manner manner = a.action.manner;
  switch (a.action.verb) {
    case Action::Verb::kTouch:
      if (!a.instrument.empty()) {
        const ObjectRecord& tool = Find(scene, a.instrument);
        out.Hold(a.instrument, manner, "take " + a.instrument + " to touch with");
        out.LookBeforeReaching(id, manner);
        out.Add({{"action", "touch"}, {"object", id}}, "touch " + id + " with " + a.instrument, manner);
        out.Add({{"action", "put"}, {"place", PlacePoint(tool.position[0], tool.position[1])}}, "put " + a.instrument + " back",
                manner);
        out.Released();
        return {};
      }
      out.FreeGripper(manner);
      out.LookBeforeReaching(id, manner);
      out.Add({{"action", "touch"}, {"object", id}}, "touch " + id, manner);
      return {};
    case Action::Verb::kPickUp:
    case Action::Verb::kLift:
      if (out.held() == id) return {};
      out.Hold(id, manner, "pick up " + id);
      return {};
    case Action::Verb::kWeigh:
      out.FreeGripper(manner);
      out.LookBeforeReaching(id, manner);
      out.Add({{"action", "weigh"}, {"object", id}}, "weigh " + id, manner);
      return {};
    case Action::Verb::kLookAt: out.Add({{"action", "look_at"}, {"object", id}}, "look at " + id, manner); return {};
    case Action::Verb::kPointAt: out.Add({{"action", "point_at"}, {"object", id}}, "point at " + id, manner); return {};
    case Action::Verb::kDrop:
      if (out.held() != id) return std::unexpected("I am not holding " + id + ".");
      out.Add({{"action", "release"}, {"object", id}}, "drop " + id, manner);
      out.Released();
      return {};
    case Action::Verb::kGiveMe: {
      if (!scene.speaker) return std::unexpected(std::string("I have not seen you yet, so I do not know where to put it."));
      const ObjectRecord& object = Find(scene, id);
      const Point& head = scene.speaker->origin;
      if (object.position[0] >= kReachX || head[0] <= kReachX) {
        return std::unexpected("I cannot bring " + id + " any nearer to you than it is.");
      }
      // Along the line from the object to the user's head, as far as the arm reaches.
      const double s = (kReachX - object.position[0]) / (head[0] - object.position[0]);
      const double y = object.position[1] + s * (head[1] - object.position[1]);
      out.Hold(id, manner, "pick up " + id + " for you");
      out.Add({{"action", "put"}, {"object", id}, {"place", PlacePoint(kReachX, y)}}, "put " + id + " down in front of you",
              manner);
      out.Released();
      return {};
    }
    case Action::Verb::kPut: {
      if (!a.destination.empty() && a.action.put == PutRelation::kUnder) {
        return PlanUnder(id, a.destination.front(), scene, manner, out);
      }
      const ObjectRecord& object = Find(scene, id);
      out.Hold(id, manner, "pick up " + id + " to move it");
      json command = {{"action", "put"}, {"object", id}};
      if (a.destination.empty()) {
        command["place"] = PlacePoint(object.position[0], object.position[1]);
      } else if (a.action.put == PutRelation::kBetween) {
        command["between"] = {a.destination.front(), a.destination.back()};
      } else {
        command[PlacementField(a.action.put)] = a.destination.front();
      }
      out.Add(std::move(command), "put " + id + " down", manner);
      out.Released();
      return {};
    }
  }
  return {};
}

}  // namespace

std::expected<std::vector<PlanStep>, std::string> PlanSteps(const std::vector<GroundedAction>& actions,
                                                            const PlanningScene& scene) {
  StepWriter out(scene);
  for (const GroundedAction& a : actions) {
    if (a.action.verb == Action::Verb::kDrop && a.objects.empty()) {
      if (!out.held()) return std::unexpected(std::string("I am not holding anything."));
      if (auto planned = PlanOne(a, *out.held(), scene, out); !planned) return std::unexpected(planned.error());
      continue;
    }
    for (const std::string& id : a.objects) {
      if (auto planned = PlanOne(a, id, scene, out); !planned) return std::unexpected(planned.error());
    }
  }
  return out.Take();
}

std::vector<PlanStep> WeighingSteps(const std::vector<std::string>& ids, const std::optional<std::string>& held,
                                    const PlanningScene& scene) {
  PlanningScene holding = scene;
  holding.held = held;
  StepWriter out(holding);
  for (const std::string& id : ids) {
    out.FreeGripper(Manner::kNormal);
    out.LookBeforeReaching(id, Manner::kNormal);
    out.Add({{"action", "weigh"}, {"object", id}}, "weigh " + id + " to tell how heavy it is", Manner::kNormal);
  }
  return out.Take();
}

}  // namespace simrip::language
