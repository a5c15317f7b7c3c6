// SimRip — the procedures, each built from a few phases: moves, squeezes, opens, samples.
#include "control/procedures.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "control/format.hpp"
#include "robot/dynamics.hpp"
#include "robot/inverse_kinematics.hpp"
#include "robot/kinematics.hpp"
#include "robot/vantage.hpp"

namespace simrip {
namespace {

//! m above the table within which an object's believed bottom means it rests on the table.
constexpr double kOnTheTable = 0.01;

const Eigen::Vector3d kDown(0.0, 0.0, -1.0);
//! m below a move's goal height within which the tool need not rise first.
constexpr double kRiseSlack = 0.01;

struct WeighSamples {
  std::vector<double> kg;
};

}  // namespace

Skills::Skills(ArmController& controller, const SkillOptions& options) : controller_(controller), options_(options) {}

std::unique_ptr<Procedure> Skills::Make(std::string name, std::vector<Phase> phases, std::vector<Phase> closing) const {
  auto procedure = std::make_unique<Procedure>(controller_, std::move(name), std::move(phases), std::move(closing));
  procedure->WatchForHand(hand_watch_, options_.max_hand_wait);
  return procedure;
}

double Skills::MoveTime(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double pace) const {
  return std::max(options_.min_move_time, (to - from).norm() / options_.speed) / pace;
}

Eigen::Vector3d Skills::TargetPoint() const {
  return ForwardKinematics(controller_.model(), controller_.joint_target()).grasp_W;
}

bool Skills::Reachable(const ReachTarget& goal) const {
  return SolveReach(controller_.model(), goal, controller_.joint_target()).ok();
}

Phase Skills::Check(std::string name, std::string reason) {
  return {std::move(name), [reason] { return reason; }, [](const Proprioception&, double) { return PhaseResult::Next(); }};
}

Eigen::Vector3d Skills::ClosingAxis() const {
  return holding_ ? ClosingDirection(holding_->spread) : Eigen::Vector3d::UnitY();
}

FingerSpread Skills::ReleaseSpread() const {
  if (!holding_) return {1, controller_.model().gripper.max_opening};
  const int axis = holding_->spread.axis;
  const double margin = 2.0 * options_.grip.min_margin;
  const double past_object = std::min(holding_->spread.opening, holding_->size[axis] + margin);
  return {axis, std::min(std::max(past_object, holding_->width + margin), controller_.model().gripper.max_opening)};
}

void Skills::SetHolding(std::optional<Holding> holding) {
  holding_ = std::move(holding);
  controller_.LearnPayload(holding_.has_value(), holding_ ? holding_->grasp_height : 0.0);
}

Phase Skills::Move(std::string name, std::function<ReachTarget()> goal_fn, double pace,
                   std::function<bool(const Eigen::Vector3d&)> held_short) {
  auto goal = std::make_shared<ReachTarget>();
  auto duration = std::make_shared<double>(0.0);
  Phase phase;
  phase.name = std::move(name);
  phase.start = [this, goal, duration, goal_fn, pace]() -> std::string {
    *goal = goal_fn();
    const ArmFrames f = ForwardKinematics(controller_.model(), controller_.joint_target());
    *duration = MoveTime(f.grasp_W + goal->tool_offset * f.approach(), goal->position, pace);
    const IkResult r = controller_.MoveTo(*goal, *duration);
    return r.ok() ? std::string() : DescribeFailure(r);
  };
  phase.tick = [this, goal, duration, held_short](const Proprioception& sensed, double t) {
    const ArmFrames f = ForwardKinematics(controller_.model(), sensed.joint_angles);
    const Eigen::Vector3d off = f.grasp_W + goal->tool_offset * f.approach() - goal->position;
    const double error = off.norm();
    // An unknown load sags the arm a few millimetres under PD (0.2 kg: about 6 mm).
    const double tolerance = holding_ ? options_.loaded_settle_tolerance : options_.settle_tolerance;
    const bool still = controller_.motion_done() && controller_.estimated_rates().norm() < 0.05;
    if (still && (error < tolerance || (held_short && held_short(off)))) return PhaseResult::Next();
    if (t > *duration + options_.settle_timeout) {
      return PhaseResult::Fail(Format("did not settle: %.3f m from the target", error));
    }
    return PhaseResult::Continue();
  };
  return phase;
}

Phase Skills::MoveIfNeeded(std::string name, std::function<std::optional<ReachTarget>()> goal_fn, double pace) {
  auto move = std::make_shared<Phase>();
  auto skipped = std::make_shared<bool>(false);
  return {name,
          [this, name, goal_fn, pace, move, skipped] {
            const std::optional<ReachTarget> goal = goal_fn();
            *skipped = !goal;
            if (*skipped) return std::string();
            *move = Move(name, [to = *goal] { return to; }, pace);
            return move->start();
          },
          [move, skipped](const Proprioception& sensed, double t) {
            return *skipped ? PhaseResult::Next() : move->tick(sensed, t);
          }};
}

Phase Skills::RiseFor(std::function<ReachTarget()> goal_fn, double pace) {
  return MoveIfNeeded(
      "rise",
      [this, goal_fn]() -> std::optional<ReachTarget> {
        const ReachTarget goal = goal_fn();
        const ArmFrames f = ForwardKinematics(controller_.model(), controller_.joint_target());
        const Eigen::Vector3d from = f.grasp_W + goal.tool_offset * f.approach();
        if (from.z() >= goal.position.z() - kRiseSlack) return std::nullopt;
        ReachTarget up = goal;
        up.position = {from.x(), from.y(), goal.position.z()};
        return up;
      },
      pace);
}

Phase Skills::Lower(std::function<ReachTarget()> goal, double pace) {
  return Move("lower", std::move(goal), pace, [this](const Eigen::Vector3d& off) {
    return off.z() > 0.0 && off.z() < options_.landing_tolerance && off.head<2>().norm() < options_.loaded_settle_tolerance;
  });
}

Phase Skills::Squeeze() {
  return {"squeeze",
          [this] {
            controller_.SetGripperForce(options_.squeeze_force);
            return std::string();
          },
          [this](const Proprioception& sensed, double t) {
            if (t < 0.4) return PhaseResult::Continue();  // the fingers travel and the contact settles
            if (sensed.gripper_pressure >= options_.min_pressure) return PhaseResult::Next();
            return PhaseResult::Fail(
                Format("closed on nothing (opening %.3f m, pressure %.2f N)", sensed.gripper_opening,
                            sensed.gripper_pressure));
          }};
}

Phase Skills::Open(std::function<double()> gap_fn) {
  auto gap = std::make_shared<double>(0.0);
  return {"open",
          [this, gap, gap_fn] {
            *gap = std::min(gap_fn(), controller_.model().gripper.max_opening);
            controller_.OpenGripperTo(*gap, options_.open_force);
            return std::string();
          },
          [this, gap](const Proprioception& sensed, double t) {
            if (sensed.gripper_opening > *gap - 0.003) {
              SetHolding(std::nullopt);
              return PhaseResult::Next();
            }
            if (t > 1.0) return PhaseResult::Fail(Format("fingers stuck at %.3f m", sensed.gripper_opening));
            return PhaseResult::Continue();
          }};
}

Phase Skills::LookPhase(const Eigen::Vector3d& point, double pace) {
  struct Plan {
    Vantage vantage;
    bool rising = false;
    double rise_to = 0.0;     //!< m: the grasp point's height the rise ends at
    double turn_start = 0.0;  //!< phase seconds when the turn began
    double duration = 0.0;
  };
  auto plan = std::make_shared<Plan>();
  // Solves from where the arm is meant to be now and starts the move to the vantage.
  auto turn = [this, point, plan, pace]() -> std::string {
    const ArmModel& m = controller_.model();
    const JointVector& from = controller_.joint_target();
    if (point.z() < options_.look_from_above_below) {
      plan->vantage = SolveVantage(m, point, from, options_.vantage);
    } else {
      const IkResult r = SolveLookAt(m, point, from);
      plan->vantage = {r, ForwardKinematics(m, r.q).X_WC.translation(), false};
    }
    const IkResult& r = plan->vantage.ik;
    if (!r.ok()) return Format("cannot face the point (best gaze %.3f rad off)", r.angle_error);
    const ArmFrames start = ForwardKinematics(m, from);
    plan->duration = std::max(1.0, (plan->vantage.eye - start.X_WC.translation()).norm() / options_.speed) / pace;
    // From low among the tokens (after a grasp or a touch) the straight way sweeps the fingers
    // and what they hold across the neighbours, however high it ends: rise first.
    const double clearance = std::max(options_.look_clearance, HighestTop() + options_.above_tops);
    const bool low = LowestPoint(m, from) < clearance;
    const bool dips = !JointPathClear(m, from, r.q, clearance);
    plan->rising = !plan->rising && (low || dips);
    // A hover's height clears the tokens; a way that dips needs the arm high above them.
    plan->rise_to = dips ? options_.look_rise : start.grasp_W.z() + options_.hover;
    if (!plan->rising) controller_.MoveJoints(r.q, plan->duration);
    return {};
  };
  Phase rise = Move(
      "rise",
      [this, plan] {
        const ArmFrames f = ForwardKinematics(controller_.model(), controller_.joint_target());
        const Eigen::Vector3d up(f.grasp_W.x(), f.grasp_W.y(), std::max(f.grasp_W.z(), plan->rise_to));
        return ReachTarget{up, f.approach(), {}, 0.0};
      },
      pace);
  Phase look;
  look.name = "look";
  look.start = [turn, plan, start = rise.start]() -> std::string {
    plan->rising = false;
    const std::string failure = turn();
    return failure.empty() && plan->rising ? start() : failure;
  };
  look.tick = [this, point, plan, turn, tick = rise.tick](const Proprioception& sensed, double t) {
    if (plan->rising) {
      const PhaseResult risen = tick(sensed, t);
      if (risen.kind != PhaseResult::kNext) return risen;
      plan->turn_start = t;
      const std::string failure = turn();  // from where the rise left the arm, rising no more
      return failure.empty() ? PhaseResult::Continue() : PhaseResult::Fail(failure);
    }
    const ArmFrames f = ForwardKinematics(controller_.model(), sensed.joint_angles);
    const double off = std::acos(std::clamp(f.gaze().dot((point - f.X_WH.translation()).normalized()), -1.0, 1.0));
    if (controller_.motion_done() && off < 0.03) return PhaseResult::Next();
    if (t - plan->turn_start > plan->duration + options_.settle_timeout) {
      return PhaseResult::Fail(Format("gaze %.3f rad off", off));
    }
    return PhaseResult::Continue();
  };
  return look;
}

std::vector<Phase> Skills::LookBack(std::function<Eigen::Vector3d()> where, double pace) {
  auto look = std::make_shared<Phase>();
  auto skipped = std::make_shared<bool>(false);
  Phase back{"look back",
             [this, where, pace, look, skipped] {
               *look = LookPhase(where(), pace);
               *skipped = !look->start().empty();
               return std::string();
             },
             [look, skipped](const Proprioception& sensed, double t) {
               if (*skipped) return PhaseResult::Next();
               const PhaseResult r = look->tick(sensed, t);
               return r.kind == PhaseResult::kFail ? PhaseResult::Next() : r;
             }};
  return {back, TakeIn()};
}

Phase Skills::HoldStill(std::string name, double seconds) {
  return {std::move(name),
          [this] {
            controller_.Hold();
            return std::string();
          },
          [seconds](const Proprioception&, double t) {
            return t + kControlPeriodSeconds >= seconds ? PhaseResult::Next() : PhaseResult::Continue();
          }};
}

Phase Skills::TakeIn() { return HoldStill("take in", options_.look_dwell); }

std::unique_ptr<Procedure> Skills::LookAt(const Eigen::Vector3d& point, double pace) {
  return Make("look_at", std::vector<Phase>{LookPhase(point, pace), TakeIn()});
}

Phase Skills::FeelDown(const Eigen::Vector3d& from, const Eigen::Vector3d& bottom, double tip, const Pointing& pointing,
                       double pace, std::shared_ptr<Eigen::Vector3d> contact) {
  const double probe_time = (from - bottom).norm() / (options_.touch_probe_speed * pace);
  auto behind = std::make_shared<int>(0);  //!< ticks in a row the fingertips lagged the descent
  Phase probe;
  probe.name = "probe";
  probe.start = [this, tip, bottom, pointing, probe_time, behind]() -> std::string {
    const ArmFrames f = ForwardKinematics(controller_.model(), controller_.joint_target());
    const Eigen::Vector3d start = f.grasp_W + tip * f.approach();
    const ReachTarget end{bottom, pointing.approach, pointing.across, tip};
    const IkResult r = SolveReach(controller_.model(), end, controller_.joint_target());
    if (!r.ok()) return DescribeFailure(r);
    // At a constant speed, so the speed at contact is the probe's whatever the belief's error.
    controller_.Follow(
        [start, bottom, pointing, probe_time, tip](double t) {
          return ReachTarget{start + std::clamp(t / probe_time, 0.0, 1.0) * (bottom - start), pointing.approach,
                             pointing.across, tip};
        },
        probe_time);
    *behind = 0;
    return {};
  };
  // A contact: the sensed tool point falls behind the descending target (something holds the
  // arm up) two ticks in a row.
  probe.tick = [this, tip, pointing, probe_time, bottom, contact, behind](const Proprioception& sensed, double t) {
    const ArmFrames f = ForwardKinematics(controller_.model(), sensed.joint_angles);
    const Eigen::Vector3d at = f.grasp_W + tip * f.approach();
    const std::optional<ReachTarget>& goal = controller_.reach_target();
    const double lag = goal ? (goal->position - at).dot(pointing.approach) : 0.0;
    *behind = lag > options_.touch_contact_lag ? *behind + 1 : 0;
    if (*behind >= 2) {
      *contact = at;
      // Stop where the fingertips are, so the PD stops pressing.
      controller_.Follow([at, tip, pointing](double) { return ReachTarget{at, pointing.approach, pointing.across, tip}; },
                         0.0);
      return PhaseResult::Next();
    }
    if (t > probe_time + 0.5) {
      return PhaseResult::Fail(Format("felt nothing down to z = %.3f m", bottom.z()));
    }
    return PhaseResult::Continue();
  };
  return probe;
}

std::unique_ptr<Procedure> Skills::Touch(const Eigen::Vector3d& point, double pace) {
  const double tip = controller_.model().gripper.finger_size.z() / 2.0;
  Phase close{"close",
              [this] {
                controller_.SetGripperForce(options_.touch_close_force);  // closed fingers make one probe
                return std::string();
              },
              [](const Proprioception&, double) { return PhaseResult::Next(); }};
  // The believed top may be off by a centimetre or two, and the arm is heavy next to a 50 g
  // ball: a move that ends on the believed top may strike the true one at speed, or press into
  // it, and a ball struck or pressed off its top rolls away. So the fingertips come down to
  // just above the believed top, then feel their way down slowly and back off the way they
  // came from the first contact. They come straight down, the head turned clear of the tops
  // beside it, else leaning away from them.
  const auto turn = HeadTurn(point + Eigen::Vector3d(0, 0, tip), [&](const Eigen::Vector3d& closing) {
    const Eigen::Vector3d high = point + Eigen::Vector3d(0, 0, options_.hover);
    return Reachable({high, kDown, closing, tip}) && Reachable({point, kDown, closing, tip});
  });
  const std::optional<HandPose> lean = turn ? std::nullopt : Lean(point);
  const Eigen::Vector3d approach = lean ? lean->approach : kDown;
  const std::optional<Eigen::Vector3d> across = lean ? std::optional(lean->closing) : turn.value_or(std::nullopt);
  const Eigen::Vector3d above = point - options_.touch_probe_above * approach;
  const Eigen::Vector3d bottom = point + options_.touch_probe_below * approach;
  auto contact = std::make_shared<Eigen::Vector3d>(point);
  const Eigen::Vector3d high = point - options_.hover * approach;
  const auto hover = [=, this] { return AboveTheTops({high, approach, across, tip}); };
  std::vector<Phase> phases{
      Check("check room", turn || lean ? std::string() : turn.error()), close, RiseFor(hover, pace),
      Move("hover", hover, pace), Move("approach", [=] { return ReachTarget{above, approach, across, tip}; }, pace),
      FeelDown(above, bottom, tip, {approach, across}, pace, contact),
      Move("back off",
           [=, this] { return ReachTarget{*contact - options_.touch_back_off * approach, approach, across, tip}; },
           pace)};
  return Make("touch", std::move(phases), LookBack([point] { return point; }, pace));
}

std::unique_ptr<Procedure> Skills::PointAt(const Eigen::Vector3d& point, double pace) {
  Phase aim;
  aim.name = "aim";
  auto goal = std::make_shared<ReachTarget>();
  aim.start = [this, point, goal, pace]() -> std::string {
    const ArmModel& m = controller_.model();
    const Eigen::Vector3d shoulder = m.base + Eigen::Vector3d(0, 0, m.links[0].length + 0.15);
    const Eigen::Vector3d along = (point - shoulder).normalized();
    IkResult last;
    for (double standoff : {0.25, 0.35, 0.45, 0.6}) {
      *goal = ReachTarget{point - standoff * along, along, {}, 0.0};
      last = controller_.MoveTo(*goal, MoveTime(TargetPoint(), goal->position, pace));
      if (last.ok()) return {};
    }
    return DescribeFailure(last);
  };
  aim.tick = [this, point, goal, pace](const Proprioception& sensed, double t) {
    const ArmFrames f = ForwardKinematics(controller_.model(), sensed.joint_angles);
    const double off = std::acos(std::clamp(f.approach().dot((point - f.grasp_W).normalized()), -1.0, 1.0));
    if (controller_.motion_done() && off < 0.03) return PhaseResult::Next();
    if (t > 4.0 / pace + options_.settle_timeout) return PhaseResult::Fail(Format("pointing %.3f rad off", off));
    return PhaseResult::Continue();
  };
  return Make("point_at", std::vector<Phase>{aim});
}

std::vector<Phase> Skills::GraspPhases(const Eigen::Vector3d& centre, const Eigen::Vector3d& size, double pace,
                                       std::span<const Footprint> around) {
  const ArmModel& m = controller_.model();
  // Low objects are held above their centre so the fingertips clear what they rest on: the
  // table (an object believed within kOnTheTable of it rests there), or the object under one
  // put on another.
  const double believed_bottom = centre.z() - size.z() / 2.0;
  const double support = believed_bottom < kOnTheTable ? 0.0 : believed_bottom;
  const double grasp_z = std::max(centre.z(), support + m.gripper.finger_size.z() / 2.0 + options_.fingertip_clearance);
  const Eigen::Vector3d at(centre.x(), centre.y(), grasp_z);
  const Eigen::Vector3d up(0, 0, options_.hover);
  const auto head_room = [&](const Eigen::Vector3d& along) {
    return HeadGap(m, at.head<2>(), along.head<2>(), HeadBottom(m, at.z()), around_) >= options_.head_room;
  };
  const std::optional<FingerSpread> spread =
      ChooseGrasp(m.gripper, Footprint{centre.head<2>(), size.head<2>()}, around, options_.grip, [&](int axis) {
        const Eigen::Vector3d along = ClosingDirection({axis});
        return Reachable({at + up, kDown, along}) && Reachable({at, kDown, along}) && head_room(along);
      });
  const Eigen::Vector3d across = ClosingDirection(spread.value_or(FingerSpread{}));
  std::string unfit;
  if (!spread) {
    unfit = Format("%.3f by %.3f m is too wide for the fingers", size.x(), size.y());
  } else if (!head_room(across)) {
    unfit = "no room for the head: the tops beside the object rise to it whichever way the fingers close";
  }
  Phase remember{"hold", nullptr, [this, size, grasp_z, centre, spread](const Proprioception& sensed, double) {
                   SetHolding(Holding{size, grasp_z - centre.z(), centre, *spread, sensed.gripper_opening});
                   return PhaseResult::Next();
                 }};
  const auto hover = [=, this] { return AboveTheTops({at + up, kDown, across}); };
  const double opening = spread ? spread->opening : 0.0;
  const auto down = [=] { return ReachTarget{at, kDown, across}; };
  // A block turned on the table (the model takes its faces along W's axes) is wider across
  // the fingers than believed, and they come down on its corners: once more, wider.
  const double retry = spread ? RetryOpening(m.gripper, Footprint{centre.head<2>(), size.head<2>()}, *spread,
                                             around, options_.grip)
                              : 0.0;
  std::vector<Phase> wide{Move("rise", hover, pace), Open([retry] { return retry; }), Move("descend", down, pace)};
  return {Check("check size", unfit),
          Open([opening] { return opening; }),
          RiseFor(hover, pace),
          Move("hover", hover, pace),
          Attempts("descend", {{Move("descend", down, pace)}, std::move(wide)}),
          Squeeze(),
          remember};
}

std::unique_ptr<Procedure> Skills::Grasp(const Eigen::Vector3d& centre, const Eigen::Vector3d& size, double pace,
                                         std::span<const Footprint> around) {
  return Make("grasp", GraspPhases(centre, size, pace, around));
}

std::unique_ptr<Procedure> Skills::Lift(double height, double pace) {
  Phase up = Move(
      "lift",
      [this, height] {
        const Eigen::Vector3d over = holding_ ? holding_->picked_at : TargetPoint();
        return ReachTarget{{over.x(), over.y(), height + HangBelowGrasp()}, kDown, ClosingAxis()};
      },
      pace);
  Phase check{"check grip", nullptr, [this](const Proprioception& sensed, double) {
                if (holding_ && sensed.gripper_pressure < options_.min_pressure) {
                  SetHolding(std::nullopt);
                  return PhaseResult::Fail("dropped the object");
                }
                return PhaseResult::Next();
              }};
  return Make("lift", std::vector<Phase>{up, check});
}

std::vector<Phase> Skills::PutPhases(const Eigen::Vector3d& place, double pace) {
  auto grasp_at = [this, place] {
    return Eigen::Vector3d(place.x(), place.y(), place.z() + (holding_ ? holding_->grasp_height : 0.0) + 0.003);
  };
  Phase check{"check holding",
              [this]() -> std::string { return holding_ ? std::string() : std::string("holding nothing"); },
              [](const Proprioception&, double) { return PhaseResult::Next(); }};
  // The fingers keep the roll they grasped with; the retreat keeps it after they let go.
  auto across = std::make_shared<Eigen::Vector3d>(Eigen::Vector3d::UnitY());
  const auto above = [=, this] {
    if (holding_) *across = ClosingAxis();
    return AboveTheTops({grasp_at() + Eigen::Vector3d(0, 0, options_.hover), kDown, *across});
  };
  return {check, RiseFor(above, pace), Move("carry", above, pace),
          Lower([=, this] { return ReachTarget{grasp_at(), kDown, ClosingAxis()}; }, pace),
          Open([this] { return ReleaseSpread().opening; }), Move("retreat", above, pace)};
}

std::unique_ptr<Procedure> Skills::Put(const Eigen::Vector3d& place, double pace) {
  return Make("put", PutPhases(place, pace), LookBack([place] { return place; }, pace));
}

bool Skills::CanSetDown(const Eigen::Vector2d& spot, std::span<const Standing> around) const {
  if (!holding_) return false;
  const Eigen::Vector3d at(spot.x(), spot.y(), holding_->size.z() / 2.0 + holding_->grasp_height);
  const ArmModel& m = controller_.model();
  return Reachable({at + Eigen::Vector3d(0, 0, options_.hover), kDown, ClosingAxis()}) &&
         Reachable({at, kDown, ClosingAxis()}) &&
         HeadGap(m, spot, ClosingAxis().head<2>(), HeadBottom(m, at.z()), around) >= options_.head_room;
}

std::unique_ptr<Procedure> Skills::Release(double pace) {
  // Backing off clears the fingers from what they let go; a hand already a hover's height up
  // (after a look, say) is clear, and often could not rise further.
  const auto back_off = [this]() -> std::optional<ReachTarget> {
    const Eigen::Vector3d at = TargetPoint();
    if (at.z() - controller_.model().gripper.finger_size.z() / 2.0 >= options_.hover) return std::nullopt;
    return ReachTarget{at + Eigen::Vector3d(0, 0, 0.05), kDown, {}};
  };
  std::vector<Phase> phases{Open([this] { return ReleaseSpread().opening; }), MoveIfNeeded("back off", back_off, pace)};
  const auto below = [this] {
    const Eigen::Vector3d at = TargetPoint();
    return Eigen::Vector3d(at.x(), at.y(), 0.0);
  };
  return Make("release", std::move(phases), LookBack(below, pace));
}

std::unique_ptr<Procedure> Skills::Pause(double seconds) {
  return Make("pause", std::vector<Phase>{HoldStill("hold", seconds)});
}

std::unique_ptr<Procedure> Skills::Weigh(const Eigen::Vector3d& centre, const Eigen::Vector3d& size, double pace,
                                         std::span<const Footprint> around) {
  std::vector<Phase> phases = GraspPhases(centre, size, pace, around);
  phases.push_back(Move(
      "lift", [this] { return ReachTarget{TargetPoint() + Eigen::Vector3d(0, 0, 0.1), kDown, ClosingAxis()}; },
      pace));
  auto samples = std::make_shared<WeighSamples>();
  for (int stroke = 0; stroke < options_.weigh_strokes; ++stroke) {
    const double dz = (stroke % 2 == 0 ? -1.0 : 1.0) * options_.weigh_stroke;
    phases.push_back(Move(
        "stroke",
        [this, dz] { return ReachTarget{TargetPoint() + Eigen::Vector3d(0, 0, dz), kDown, ClosingAxis()}; },
        pace));
    // Held still, the sensed torques carry gravity on the arm and the load: what the model's
    // gravity torques leave over, projected on a unit load's torques, is the load's mass.
    phases.push_back({"sample", nullptr, [this, samples](const Proprioception& sensed, double t) {
                        if (t < options_.weigh_settle) return PhaseResult::Continue();
                        const ArmModel& m = controller_.model();
                        const JointVector unit = UnitLoadTorques(m, sensed.joint_angles);
                        const JointVector left = sensed.joint_torques - GravityTorques(m, sensed.joint_angles);
                        samples->kg.push_back(unit.dot(left) / unit.squaredNorm());
                        if (t < options_.weigh_settle + options_.weigh_window) return PhaseResult::Continue();
                        if (sensed.gripper_pressure < options_.min_pressure) return PhaseResult::Fail("dropped the object");
                        return PhaseResult::Next();
                      }});
  }
  phases.push_back({"estimate", nullptr, [samples](const Proprioception&, double) {
                      const auto& kg = samples->kg;
                      const double mean = std::accumulate(kg.begin(), kg.end(), 0.0) / kg.size();
                      double square = 0.0;
                      for (double x : kg) square += (x - mean) * (x - mean);
                      PhaseResult r = PhaseResult::Next();
                      r.reading = std::pair(mean, std::sqrt(square / std::max<std::size_t>(1, kg.size() - 1)));
                      return r;
                    }});
  for (Phase& phase : PutPhases(centre, pace)) phases.push_back(std::move(phase));
  return Make("weigh", std::move(phases), LookBack([centre] { return centre; }, pace));
}

}  // namespace simrip
