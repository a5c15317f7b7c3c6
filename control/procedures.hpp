// SimRip — Ripley's procedures: look_at, touch, point_at, grasp, lift, put, release, weigh.
// Targets are believed positions (numbers from a caller or the mental model); nothing here
// can see the plant's truth. Objects are assumed to rest on the table (top at z = 0) with
// their faces along W's axes.
#pragma once

#include <expected>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "control/grip_room.hpp"
#include "control/head_room.hpp"
#include "control/procedure.hpp"
#include "robot/vantage.hpp"

namespace simrip {

struct SkillOptions {
  double speed = 0.25;            //!< m/s of the target point on long moves
  double min_move_time = 0.6;     //!< s
  double settle_tolerance = 0.005;  //!< m: a move ends when the sensed tool point is this close
  double loaded_settle_tolerance = 0.015;  //!< m, the same while holding an object
  double settle_timeout = 3.0;    //!< s past a move's end before it fails
  double squeeze_force = 10.0;    //!< N per finger while holding
  double open_force = 3.0;        //!< N per finger holding the fingers open
  double min_pressure = 2.0;      //!< N: less, and the fingers hold nothing
  double hover = 0.08;            //!< m above a grasp, touch or place before descending
  double touch_probe_above = 0.02;  //!< m above the believed top where a touch starts feeling its way down
  double touch_probe_below = 0.02;  //!< m below it where a touch that felt nothing gives up
  double touch_probe_speed = 0.01;  //!< m/s of that descent, at pace 1
  double touch_contact_lag = 0.001;  //!< m the fingertips fall behind the descent when something holds them up
  double touch_close_force = 1.0;  //!< N per finger holding the fingers closed for a touch
  double touch_back_off = 0.006;    //!< m a touch rises straight up after the contact
  double landing_tolerance = 0.04;  //!< m above a lowering's goal where a held object may land
  double fingertip_clearance = 0.005;  //!< m between fingertips and what a low object rests on, grasping it
  double weigh_stroke = 0.05;     //!< m up and down while weighing
  int weigh_strokes = 4;
  double weigh_settle = 0.25;     //!< s after each stroke before sampling
  double weigh_window = 0.4;      //!< s of torque samples per stroke
  double look_from_above_below = kLookFromAboveBelow;  //!< m (robot/vantage.hpp)
  double look_clearance = 0.05;   //!< m: the way to a vantage keeps the arm this high (or as high as it starts)
  //! m the arm keeps above the highest top around (KnowSurroundings) on the way to a vantage,
  //! if that is higher than look_clearance (a joint path clear of the table by 5 cm swept the
  //! fingers across the top edge of a 5.5 cm block 2 cm from the 3 cm one just touched), and
  //! what hangs lowest keeps above it on a move across the table to a hover (a ball carried
  //! 10 cm up swept the top block off a pile 10.3 cm high).
  double above_tops = 0.02;
  //! m the head's outline keeps from the tops that rise to its height beside a descent
  //! (HeadGap): a touch of a 3 cm ball beside a pile brought the head's bottom onto the pile.
  double head_room = 0.005;
  //! rad off vertical a touch leans its gripper, in order, where no turn of the head straight
  //! down leaves it head_room (a ball beside a pile): the head leans away from the tops.
  std::vector<double> lean_tilts{0.25, 0.45};
  double look_rise = 0.25;        //!< m the grasp point first rises to when the way would dip lower
  VantageOptions vantage;         //!< where a look at a table point looks from
  GripRoomOptions grip;           //!< how wide the fingers open among neighbours
  //! s the head stays still after a look (look_at's, and the one that ends touch, put, weigh
  //! and release): frames from a settled camera are what perception trusts to find objects
  //! there, or to judge them gone (0.5 s to settle, 0.6 s of misses: Objecter3DConfig).
  double look_dwell = 1.2;
  //! s a procedure waits at a stretch for the user's hand to leave its way before it fails
  //! (Procedure::WatchForHand).
  double max_hand_wait = 15.0;
};

//! What the gripper is holding, as far as the robot knows.
struct Holding {
  Eigen::Vector3d size;       //!< believed object size
  double grasp_height = 0.0;  //!< the grasp point's height above the object's centre
  Eigen::Vector3d picked_at = Eigen::Vector3d::Zero();  //!< the object's centre where it was grasped
  FingerSpread spread;        //!< the axis the fingers closed along, and how wide they opened
  double width = 0.0;         //!< how far apart the fingers stopped on it: wider than `size`
                              //!< when they hold a turned block by its corners
};

//! Each procedure takes a `pace`: its arm moves go at pace × SkillOptions' speed, each taking
//! 1/pace the time, floor (min_move_time) included; 0.5 is slow, 1 normal. The gripper's
//! timings and weighing's settle and sampling windows do not scale.
class Skills {
 public:
  explicit Skills(ArmController& controller, const SkillOptions& options = {});

  //! Points the camera's optical axis through `point`: from a vantage above a point on the
  //! table, so it and its neighbours are seen from above; else (a far or high point) by turning.
  //! Then holds the head still while the camera takes in the view (TakeIn).
  std::unique_ptr<Procedure> LookAt(const Eigen::Vector3d& point, double pace = 1.0);
  //! Brings the closed fingertips down onto `point` (e.g. an object's top) from above, then
  //! looks at it (each of touch, put, weigh and release ends with that look, see LookBack).
  std::unique_ptr<Procedure> Touch(const Eigen::Vector3d& point, double pace = 1.0);
  //! Points the closed gripper at `point` from a distance.
  std::unique_ptr<Procedure> PointAt(const Eigen::Vector3d& point, double pace = 1.0);
  //! Opens, comes down over the object from above, squeezes; fails if it closes on nothing.
  //! The fingers close along W's y, or x where the believed neighbours `around` leave more
  //! room that way, and open only as wide as those neighbours allow (ChooseGrasp).
  std::unique_ptr<Procedure> Grasp(const Eigen::Vector3d& centre, const Eigen::Vector3d& size, double pace = 1.0,
                                   std::span<const Footprint> around = {});
  //! Holds the held object `height` above the table top (its bottom), over where it was
  //! picked up, fingers down: a lift straight after a grasp raises it by that much, a second
  //! lift leaves it there, and a lift after a look brings it back from the vantage. Holding
  //! nothing, the fingertips go to that height under or over where the hand is. Fails if the
  //! held object slips out.
  std::unique_ptr<Procedure> Lift(double height, double pace = 1.0);
  //! Carries the held object so its centre comes to `place`, sets it down, lets go and looks.
  std::unique_ptr<Procedure> Put(const Eigen::Vector3d& place, double pace = 1.0);
  //! Opens the fingers, backs away upward unless the hand is already a hover's height above
  //! the table, and looks at the table below.
  std::unique_ptr<Procedure> Release(double pace = 1.0);
  //! Holds the arm where it is for `seconds` ("pause"): the gripper as it is, time passing.
  std::unique_ptr<Procedure> Pause(double seconds);
  //! Grasps, lifts, moves up and down reading joint torques, puts the object back, looks. The
  //! outcome's value is the load the self-model does not explain, in kg, with its spread.
  std::unique_ptr<Procedure> Weigh(const Eigen::Vector3d& centre, const Eigen::Vector3d& size, double pace = 1.0,
                                   std::span<const Footprint> around = {});

  //! The objects believed around where the next procedures act (the one held left out):
  //! looks and moves across the table keep above_tops over their highest top, and touches,
  //! grasps and set-downs turn the head clear of their tops (HeadGap).
  void KnowSurroundings(std::vector<Standing> around) { around_ = std::move(around); }
  //! The user's hand as the robot sees it: the procedures made from now on wait while it is in
  //! their way (null: they never wait). It must outlive them.
  void WatchForHand(const HandWatch* watch) { hand_watch_ = watch; }

  const std::optional<Holding>& holding() const { return holding_; }
  const ArmModel& arm() const { return controller_.model(); }
  //! Whether the held object can be carried over `spot` (its centre in W's xy) and lowered
  //! onto the table there, from where the arm is meant to be now, the head clear of the tops
  //! of `around` (HeadGap). False holding nothing.
  bool CanSetDown(const Eigen::Vector2d& spot, std::span<const Standing> around = {}) const;
  //! The spread that lets the held object go: just wider than it along the closing axis
  //! (fully open when holding nothing), so the fingers stay clear of its neighbours.
  FingerSpread ReleaseSpread() const;

 private:
  //! A move to `goal`; it ends when the sensed tool point settles there or, where
  //! `held_short` says so of the point's offset from the goal, short of it.
  Phase Move(std::string name, std::function<ReachTarget()> goal, double pace,
             std::function<bool(const Eigen::Vector3d&)> held_short = {});
  //! Straight up to the height of `goal` (asked when the phase begins), when the tool is lower:
  //! so the move to `goal` that follows runs above the table's tokens, not through them.
  Phase RiseFor(std::function<ReachTarget()> goal, double pace);
  //! A move lowering the held object onto its place: it also ends when the object lands
  //! early (it slipped down in the fingers while carried), the arm held up above the goal.
  Phase Lower(std::function<ReachTarget()> goal, double pace);
  //! Descends from where the fingertips are (`from`, which times it) to `bottom`, pointing the
  //! gripper as `pointing` says, at the touch probe's speed and ends at the first contact, where the fingertips stop and `contact` is
  //! set; fails when nothing was felt.
  //! How a descent points the gripper: along `approach`, the fingers closing along `across` (none: any).
  struct Pointing {
    Eigen::Vector3d approach;
    std::optional<Eigen::Vector3d> across;
  };
  Phase FeelDown(const Eigen::Vector3d& from, const Eigen::Vector3d& bottom, double tip, const Pointing& pointing,
                 double pace, std::shared_ptr<Eigen::Vector3d> contact);
  //! A Move to the target `goal` gives when the phase begins; none, and the phase is skipped.
  Phase MoveIfNeeded(std::string name, std::function<std::optional<ReachTarget>()> goal, double pace);
  //! The look: the move to the vantage (or the turn), after a rise straight up when the
  //! straight joint path there would dip toward the table.
  Phase LookPhase(const Eigen::Vector3d& point, double pace);
  //! A careful robot's last step, whether the act succeeded or failed: a look at where it
  //! acted (`where`, asked when the look begins), then the head held still while the camera
  //! takes in the view, so the next command starts from a current picture. A look that cannot
  //! be made is left out: the act itself is over.
  std::vector<Phase> LookBack(std::function<Eigen::Vector3d()> where, double pace);
  //! The arm held where it is for `seconds`, the gripper as it is.
  Phase HoldStill(std::string name, double seconds);
  //! The head held still for SkillOptions::look_dwell after a look.
  Phase TakeIn();
  Phase Squeeze();
  //! Opens the fingers to the gap `gap` gives when the phase begins; the gripper then holds nothing.
  Phase Open(std::function<double()> gap);
  std::vector<Phase> GraspPhases(const Eigen::Vector3d& centre, const Eigen::Vector3d& size, double pace,
                                 std::span<const Footprint> around);
  std::vector<Phase> PutPhases(const Eigen::Vector3d& place, double pace);
  double MoveTime(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double pace) const;
  Eigen::Vector3d TargetPoint() const;  //!< where the controller's target point is now
  //! Whether the inverse kinematics finds `goal` from where the arm is meant to be now.
  bool Reachable(const ReachTarget& goal) const;
  double HighestTop() const;  //!< of the objects around, m above the table (0: none)
  //! m below the grasp point that what hangs lowest reaches: the held object's bottom, or the fingertips.
  double HangBelowGrasp() const;
  //! `hover` raised, where the arm can take it, so that what hangs lowest passes above_tops
  //! over the highest top around on the way there.
  ReachTarget AboveTheTops(ReachTarget hover) const;
  //! The closing axis for a descent whose grasp point comes down to `grasp`: none (any turn
  //! will do) when no top around rises near the head's bottom there; else the turn that
  //! `usable` accepts and that leaves the head the most room. An error when even that leaves
  //! less than head_room.
  std::expected<std::optional<Eigen::Vector3d>, std::string> HeadTurn(
      const Eigen::Vector3d& grasp, const std::function<bool(const Eigen::Vector3d&)>& usable) const;
  //! A touch of `point` leaning the gripper (SkillOptions::lean_tilts) so that its head and
  //! fingers keep head_room from every top around but the one under the fingertips, and the
  //! arm can take it: the first lean that does, or none.
  std::optional<HandPose> Lean(const Eigen::Vector3d& point) const;
  //! A phase that fails at once with `reason`, or passes when it is empty.
  static Phase Check(std::string name, std::string reason);
  //! W's axis the fingers close along: the held object's grasp's, else W's y.
  Eigen::Vector3d ClosingAxis() const;
  //! What the gripper now holds; while it holds anything the controller learns its weight.
  void SetHolding(std::optional<Holding> holding);
  //! A procedure of these phases, watching for the user's hand.
  std::unique_ptr<Procedure> Make(std::string name, std::vector<Phase> phases, std::vector<Phase> closing = {}) const;

  ArmController& controller_;
  SkillOptions options_;
  std::optional<Holding> holding_;
  std::vector<Standing> around_;
  const HandWatch* hand_watch_ = nullptr;
};

}  // namespace simrip
