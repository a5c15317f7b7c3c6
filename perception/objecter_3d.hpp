// SimRip — the 3-D Objecter: decides, frame by frame, what the percepts mean for the mental
// model's objects. A percept near an object's predicted position, of its colour, size and
// shape, is that object seen again; one matching nothing, confirmed by the 2-D Objecter,
// lying on the table and neither inside an object the model has nor on the image of one it
// missed, is a new object; an object not seen is out of view when the camera's pose puts it
// outside the image, and occluded when it should be in sight. Occlusion is never evidence of
// absence: an object is gone only after `disappear_after` frames in which it was missed though
// in plain view (nothing the model has overlapping it in the image: another object, the robot's
// self-image, the user's head or hand), with no region of the frame where it should be, from a
// camera that had settled; or when the model's own physics carried it off the table's edge. Its decisions are
// observations, logged with the tick they drive, so a replayed episode makes the very same
// decisions.
#pragma once

#include <map>
#include <vector>

#include "perception/cover.hpp"
#include "perception/hand_motion.hpp"
#include "perception/percepts.hpp"
#include "world/tick_input.hpp"
#include "world/world_model.hpp"
#include "world/world_state.hpp"

namespace simrip {

//! Matching costs are sums of squared differences each over its spread, as the 2-D Objecter's.
struct Objecter3DConfig {
  //! Distance from a visible object's predicted position at one spread, metres. ODE predicts
  //! the motion between frames; what is left is the projection's error (≈ 2–5 mm) and pushes
  //! the model does not see, such as the user's fingers on a ball: 2 cm.
  double track_sd = 0.02;
  //! The same for an object not measured in the last frames (out of sight, or seen only in
  //! part), whose prediction may have drifted for seconds (a ball rolling out of view and
  //! stopping against another, one pulled under the user's hand): 8 cm.
  double reidentify_sd = 0.08;
  //! Difference of the mean colour's a and b (8-bit Lab) at one spread, the object's chroma
  //! first scaled to the percept's lightness (ChromaAtLightness). Lightness itself is left out:
  //! shading and partial views move it by tens of units, and a face turned from the light (the
  //! side a low head sees) keeps its hue but loses chroma with it, 20 units or more for a
  //! token. Token colours lie ≥ 25 units apart.
  double colour_sd = 5.0;
  //! Log ratio of sizes at one spread: 0.15 is a 16% difference, which partial occlusion
  //! may cause; the tokens' sizes (4–8 cm) differ by more.
  double log_size_sd = 0.15;
  //! A region whose size differs from its object's by more than this log ratio (12%) shows
  //! only part of it: it keeps the object seen but does not move it.
  double whole_size_change = 0.12;
  //! Added when the shapes differ: a block seen along its diagonal can look rounded, so the
  //! shape counts as evidence, not a veto.
  double shape_penalty = 4.0;
  //! No pair is made above this total: 16 is four spreads along any one term.
  double gate = 16.0;
  //! Frames an object must be missed in plain view before it is judged gone: predicted in
  //! sight, nothing the model has overlapping it in the image (FrameCover), and the camera
  //! settled (`settle_frames`), and no region of the frame where it should be (PlaceEmpty).
  //! Frames in which it is covered, the view is not settled or something is there neither count
  //! nor reset the count; a sighting or leaving the view resets it. 6 frames, 0.6 s at 10 Hz:
  //! a look of a second decides, and the robot's looks last that long (SkillOptions).
  int disappear_after = 6;
  //! A miss counts toward `disappear_after` only once this many frames have passed since one
  //! taken while the head moved or that learned the background afresh: 5 frames, 0.5 s, for
  //! the new view's foreground to settle and the 2-D Objecter to take its regions up again.
  int settle_frames = 5;
  //! Silhouettes closer than this in the image touch, pixels: touching regions merge into one
  //! (8-connected), and the capsules are only as exact as a pixel or two.
  double cover_margin_px = 3.0;
  //! An object is predicted in sight only when its whole silhouette lies this far inside the
  //! image, pixels: one cut by the border is partly seen, and its region is set aside.
  double view_margin_px = 2.0;
  //! A seen object is moved only if the percept lies farther than this from where the model
  //! has it, metres: the projection's noise (≈ 1 mm) would otherwise keep every resting
  //! object awake and jittering.
  double still_distance = 0.003;
  //! The user's hand holds what it covers once it has moved less than this in a frame,
  //! metres (0.1 m/s at 10 Hz): a hand sweeping over an object on its way is not holding it,
  //! one pressing on it before a pull is.
  double hand_still_distance = 0.01;
  //! A hand that stops after carrying an object at least this far has let go of it, metres:
  //! 5 cm is a pull, more than the hand's settling onto an object as it comes down on it.
  double min_pull = 0.05;
  //! Sizes of a plausible token, metres; regions outside (the robot's fingers, a merge of two
  //! objects, a shadow) are not instantiated.
  double min_size = 0.02;
  double max_size = 0.15;
  //! How far an object knocked away may land and still be re-identified, metres: an arm's
  //! brush sends a token 10–15 cm.
  double knock_radius = 0.25;
  //! The most a knocked object may differ in looks (AppearanceCost) from the percept taken
  //! for it: three spreads in all, a shape misread included.
  double knock_appearance_gate = 9.0;
  //! For this long after the user's hand covered an object, a newcomer that looks like it is
  //! taken for it wherever on the table, seconds: the hand, or a token the hand shoved, may
  //! have sent it farther than a knock, hidden under the hand as it went.
  double hand_disturbed_seconds = 3.0;
  //! An object the model has this far below the table's top fell off it (a push the model
  //! followed past the edge), metres: it is gone from the tabletop, seen or not. The floor,
  //! hidden under the table's edge from the head, cannot show it.
  double fallen_depth = 0.1;
  //! How far the model's own physics may carry an unseen object from where it was last seen
  //! (or set down) before a miss there sends it back, metres: such a move is the model's guess
  //! (a neighbour corrected into it, a brush of the self-image), weaker than the sighting.
  double drift_back = 0.02;
};

class Objecter3D {
 public:
  Objecter3D(const WorldModel& model, const Objecter3DConfig& config = {});

  //! The observations for the step into `tick`, from a frame taken at the instant the belief
  //! describes (belief.tick == tick − 1). Objects the world will create from them get the
  //! ids it will assign: belief.next_id onward, in order.
  std::vector<Observation> Update(const FramePercepts& frame, const WorldState& belief, Tick tick);

  const Objecter3DConfig& config() const { return config_; }

 private:
  //! The user's hand on an object, as far as the images tell.
  struct Grip {
    bool held = false;                       //!< under the hand, which came to rest on it
    std::optional<Eigen::Vector3d> carried;  //!< where the hand's last shift put it
    double pulled = 0.0;                     //!< how far the hand has carried it since it rested, metres
    bool let_go = false;                     //!< the hand stopped after a pull; until it leaves the object
  };
  struct Track {
    Eigen::Vector3d last_p_W;  //!< last measured centre
    Tick last_measured = -1;   //!< tick of that measurement
    int missed_in_sight = 0;   //!< frames in a row predicted in sight and not seen
    Grip grip;
    //! Where it was last seen, or last held by the robot's hand: the model's evidence of its place.
    std::optional<Eigen::Vector3d> sighted;
    Tick under_hand = -1;  //!< the last frame's tick at which the user's hand covered it
  };


  //! The cost of `percept` being `object`, whose colour is `lab` (8-bit Lab).
  double Cost(const ObjectState& object, const Eigen::Vector3d& lab, const ObjectPercept& percept, Tick tick) const;
  //! What `percept` says of `object`, its centre at the height the object would have: on the
  //! table, or, for one the model has resting on another, that height along the same ray
  //! (RaisedAlongRay) when that fits the object better. Vision reads every region as resting
  //! on the table, which puts a pile's upper tokens beyond it, too large.
  ObjectPercept ReadingFor(const ObjectState& object, const Eigen::Vector3d& lab, const ObjectPercept& percept,
                           const render::Camera& camera, Tick tick) const;
  //! Cost's terms but the position's: colour, size and shape.
  double AppearanceCost(const ObjectState& object, const Eigen::Vector3d& lab, const ObjectPercept& percept) const;
  //! Pairs each percept that matched nothing, and would make a new object, with an object
  //! knocked away: unmatched, not held, looking alike, and either lost (in sight where the
  //! model has it, nothing there) within `knock_radius`, or under the user's hand within the
  //! last `hand_disturbed_seconds`; the nearest in looks wins. Such an object moved faster
  //! than tracking follows (a brush of the arm, a flick, a shove); it keeps its id.
  void Reidentify(const FramePercepts& frame, const WorldState& belief, const std::vector<const ObjectState*>& alive,
                  const std::vector<Eigen::Vector3d>& lab_of, Tick tick, std::vector<int>& object_of,
                  std::vector<bool>& matched);
  bool PredictedInSight(const render::Camera& camera, const ObjectState& object) const;
  //! Whether the model has another object resting on `object`: its top is hidden then, and
  //! the part in sight has its centroid off the object's centre.
  static bool BearsAnother(const ObjectState& object, const std::vector<const ObjectState*>& alive);
  //! Whether percept `i`, cut by colour from one region with others, may have part of it
  //! hidden by one of them: one the model has nearer the camera, or one it cannot place.
  static bool MayBeHiddenInPart(std::size_t i, const FramePercepts& frame, const std::vector<int>& object_of,
                                const std::vector<const ObjectState*>& alive);
  //! `object` seen as `percept`, which ReadingFor has put at the object's height.
  void Seen(const ObjectState& object, const ObjectPercept& percept, const render::Camera& camera, Tick tick,
            std::vector<Observation>& out);
  //! `evidence`: the view has settled and nothing lies where the object should be, so a miss in
  //! plain view counts.
  void Missed(const ObjectState& object, const render::Camera& camera, const FrameCover& cover, bool evidence,
              std::vector<Observation>& out);
  bool Instantiable(const ObjectPercept& percept) const;
  //! The percepts matching no object that are new objects, as appear observations; `matched`
  //! marks the objects of `alive` some percept matched.
  void Instantiate(const std::vector<ObjectPercept>& percepts, const std::vector<int>& object_of,
                   const std::vector<const ObjectState*>& alive, const std::vector<bool>& matched,
                   const FrameCover& cover, ObjectId next_id, Tick tick, std::vector<Observation>& out);
  //! Whether no region of the frame lies where `object` should be (their footprints on the table
  //! overlapping): one there, matched to another object or not yet confirmed, may be this object
  //! mis-seen (merged with a neighbour, cut by a shadow), so its absence is not shown.
  static bool PlaceEmpty(const ObjectState& object, const std::vector<ObjectPercept>& percepts);
  //! Whether the object's centre lies, in the image, within the user's hand.
  bool UnderHand(const render::Camera& camera, const ObjectState& object) const;
  //! Moves the observation's object with the hand that holds it (by the hand's shift since the
  //! last frame); false if that changes nothing.
  bool CarryWithHand(const ObjectState& object, Observation& observation);
  void FollowHand(const FramePercepts& frame, Tick tick);

  WorldModel model_;
  Objecter3DConfig config_;
  std::map<ObjectId, Track> tracks_;
  std::optional<HandSighting> last_hand_;     //!< the hand in the last frame, if seen
  Tick last_hand_tick_ = 0;
  std::optional<cv::Rect> hand_box_;          //!< this frame's
  std::optional<Eigen::Vector3d> hand_shift_; //!< since the last frame, in the table plane
  double hand_elapsed_ = 0.0;                 //!< seconds between those frames
  int unsettled_frames_ = 0;                  //!< frames left before misses count again
};

//! What a percept says an object is: its shape, size and colour (mass unknown: 0.1 kg).
ObjectProperties PropertiesOf(const ObjectPercept& percept);

//! The height of an object's centre when it rests on the table.
double RestingHeight(const ObjectProperties& properties);

//! Where the model is told to put an object on the table: its resting height less a few
//! micrometres. An object set exactly touching the table can round to a hair above it; ODE then
//! makes no contact, the object falls for a step and is pushed back up faster than a start of
//! motion, so a first sighting on a still table logged started_moving and stopped_moving.
double SeatedHeight(const ObjectProperties& properties);

//! `percept` (read as resting on the table) as the same region reads with the object's centre
//! at `centre_height` instead: along the ray from the camera at `eye_W`, nearer it, and smaller
//! by the same ratio. Unchanged if the ray cannot reach that height in front of the camera.
ObjectPercept RaisedAlongRay(const ObjectPercept& percept, const Eigen::Vector3d& eye_W, double centre_height);

}  // namespace simrip
