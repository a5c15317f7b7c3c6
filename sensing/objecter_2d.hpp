// SimRip — the 2-D Objecter (Hsiao, Mavridis, Roy 2003): a running database of the visual
// objects seen in the head camera's frames. Each frame's regions are matched to the database
// by a minimum-cost assignment on position, size and colour; a region too far from every
// object starts a new one; an object unseen for a while is dropped; one seen for several
// frames in a row is confirmed, the signal to instantiate it in the mental model. This is the
// hysteresis against segmentation noise and brief occlusion. It works in the image, so it
// assumes the head is still between frames (the paper's simplification).
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "sensing/region_features.hpp"

namespace simrip::sensing {

//! The cost of matching a region to an object is a squared Mahalanobis distance, the sum of
//! five squared differences each divided by its spread, so the gate reads as a χ² bound.
struct ObjecterConfig {
  //! Centroid movement between consecutive frames at one standard deviation, pixels. At 10 Hz
  //! and about 1 mm per pixel at the camera's 0.6 m, a ball dragged at 0.15 m/s moves ≈ 15 px
  //! a frame. The spread grows as sqrt(1 + frames missed) — a random walk — so an object
  //! that moved while hidden can still be picked up.
  double position_sd_px = 20.0;
  //! Change of log area at one standard deviation: 0.3 is a region growing or shrinking by a
  //! third, as partial occlusion, the image border or a merge with a shadow does.
  double log_area_sd = 0.3;
  //! Change of the mean colour per Lab channel (8-bit units) at one standard deviation. L is
  //! loose because shading and partial occlusion move it by tens of units; a and b move a
  //! few units, while the token colours lie ≥ 25 units apart in a or b. This is what keeps two
  //! nearby look-alike-sized objects of different colours from trading ids.
  cv::Vec3d colour_sd{20.0, 5.0, 5.0};
  //! A pair is made only below this cost: matching costs at most `gate`, leaving the object
  //! unseen and starting a new one from the region cost `gate`. 25 is five standard
  //! deviations along any one term; χ² with 5 degrees of freedom exceeds it with p ≈ 1e-4.
  double gate = 25.0;
  //! Weight of a new sighting in the object's running size and colour, so one odd frame
  //! (a merge, a partial cover) does not overwrite what the object looks like.
  double appearance_rate = 0.3;
  //! N: an object unseen for this many consecutive frames is deleted. 60 frames is 6 s at
  //! 10 Hz. The longest cover in the built-in scenarios sets it: in `drag` the palm lies on
  //! the ball and hides it wholly for 47–49 frames while pulling it ~300 px; the `occlusion`
  //! hand hides its block for 24. A removed object lingers, unmatched, for the same 6 s; its
  //! missed_in_a_row tells the world it is not being seen meanwhile.
  int max_missed = 60;
  //! M: an object seen in this many consecutive frames is confirmed. 5 frames (0.5 s)
  //! outlasts a flicker of segmentation noise and is quick enough for a hand putting a token down.
  int confirm_after = 5;
};

//! One object in the database: where and what it was when last seen, and its history.
struct VisualObject {
  int id = 0;                  //!< unique for the Objecter's life, never reused
  cv::Point2d centroid;        //!< image position when last seen, pixels
  double area = 0.0;           //!< pixels, running
  cv::Vec3d mean_lab;          //!< 8-bit Lab, running
  Shape shape = Shape::kRound; //!< as last seen
  int frames_seen = 0;         //!< frames it was matched in, in all
  int seen_in_a_row = 0;       //!< consecutive frames matched, up to the latest
  int missed_in_a_row = 0;     //!< consecutive frames unmatched, up to the latest
  bool confirmed = false;      //!< seen confirm_after frames in a row at some point; stays so
  std::int64_t first_frame = 0;      //!< frame index it was started in
  std::int64_t last_seen_frame = 0;  //!< frame index it was last matched in
};

//! What one frame did to the database.
struct ObjecterUpdate {
  std::vector<int> ids;        //!< the object id each region went to, in the order given
  std::vector<int> added;      //!< objects this frame started
  std::vector<int> confirmed;  //!< objects confirmed by this frame
  std::vector<int> deleted;    //!< objects dropped by this frame
};

class Objecter {
 public:
  //! Throws std::invalid_argument on a non-positive spread, gate or count, or a rate outside (0, 1].
  explicit Objecter(const ObjecterConfig& config = {});

  //! Matches one frame's regions to the database and updates it. Throws std::invalid_argument
  //! on a region of no area, before changing anything.
  ObjecterUpdate Update(const std::vector<RegionFeatures>& regions);
  //! The cost of matching `region` to `object` in the next frame: the squared distance above.
  double Cost(const VisualObject& object, const RegionFeatures& region) const;

  const std::vector<VisualObject>& objects() const { return objects_; }  //!< in id order
  //! The object with this id, or null if there is none (never was, or deleted).
  const VisualObject* Find(int id) const;
  std::int64_t frames() const { return frames_; }  //!< frames updated so far
  const ObjecterConfig& config() const { return config_; }  //!< as given

 private:
  ObjecterConfig config_;
  std::vector<VisualObject> objects_;
  int next_id_ = 1;
  std::int64_t frames_ = 0;
};

}  // namespace simrip::sensing
