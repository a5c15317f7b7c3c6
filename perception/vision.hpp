// SimRip — the vision pipeline on one camera frame, the same for the simulated head camera and
// a real robot's ingested images: the frame in Lab, foreground against the learned background
// colours with the user's skin taken out, connected regions and their features, the object
// colours learned online, the 2-D Objecter, each region projected onto the table from the
// camera pose; and the user's head and hand.
#pragma once

#include <cstdint>
#include <optional>

#include <opencv2/core.hpp>

#include "perception/percepts.hpp"
#include "sensing/background_colours.hpp"
#include "sensing/colour_models.hpp"
#include "sensing/colour_split.hpp"
#include "sensing/exposure.hpp"
#include "sensing/face_detector.hpp"
#include "sensing/objecter_2d.hpp"
#include "sensing/region_features.hpp"
#include "sensing/user_head.hpp"

namespace simrip {

//! How the user's head is found. Real frames show a face, which OpenCV's stock Haar cascade
//! finds (about 150 ms a 640x480 frame); the simulator renders the head as a skin-coloured sphere with
//! no face, which the skin detector finds (the documented fallback), so that is the default.
enum class HeadDetector : std::uint8_t { kSkin, kFace };

struct VisionConfig {
  //! The background colours are learned from the first frame, objects and all (the robot
  //! needs no view of an empty table), and again whenever the camera's axis has turned by
  //! more than this (radians; 10°) or the camera moved by more than `relearn_shift` (metres)
  //! since: a head turning toward the table's edge brings the floor into view, which the first
  //! frame may not show. A still head never pays for learning again.
  double relearn_turn = 0.17;
  double relearn_shift = 0.05;
  //! Regions smaller than this are noise, pixels: a 4 cm token at 1 m still covers ≈ 300.
  int min_region_area = 50;
  sensing::BackgroundColoursConfig background;
  sensing::ExposureConfig exposure;
  sensing::ShapeConfig shape;
  sensing::ColourSplitConfig colour_split;
  sensing::ColourModelsConfig colours;
  sensing::ObjecterConfig objecter;
  sensing::UserHeadConfig user_head;
  HeadDetector head_detector = HeadDetector::kSkin;
  sensing::FaceDetectorConfig face;  //!< for HeadDetector::kFace
  //! The face detector runs on one frame in this many; the frames between keep the head it
  //! found last (where it is in the world, so a turning camera keeps it too). A user sits and
  //! moves slowly, while the cascade costs about 150 ms a 640x480 frame on one core
  //! (bench/sensing_bench): docs/INGEST.md says how to choose.
  int face_every = 1;
};

//! Counts of what the pipeline saw, for /v1/health and the benchmarks.
struct VisionCounts {
  std::int64_t frames = 0;
  std::int64_t regions = 0;
  std::int64_t heads = 0;  //!< frames in which the user's head was found
  std::int64_t face_runs = 0;  //!< frames the face detector ran on
};

class Vision {
 public:
  //! Frames must match `intrinsics`' size. Throws std::invalid_argument if the face detector
  //! asked for cannot load its cascade.
  explicit Vision(const render::Intrinsics& intrinsics, const VisionConfig& config = {});

  //! Percepts of one BGR frame (CV_8UC3) taken from camera pose X_WC. Throws
  //! std::invalid_argument on a frame of the wrong size or type, before changing anything.
  FramePercepts See(const cv::Mat& bgr, const Eigen::Isometry3d& X_WC);

  const VisionCounts& counts() const { return counts_; }
  const render::Intrinsics& intrinsics() const { return intrinsics_; }

 private:
  //! Whether the camera looks at another part of the scene than when the background was learned.
  bool NewView(const Eigen::Isometry3d& X_WC) const;
  //! The user's head and hand among the frame's skin regions.
  void FindUser(const cv::Mat& bgr, const Eigen::Isometry3d& X_WC, FramePercepts& percepts);

  render::Intrinsics intrinsics_;
  VisionConfig config_;
  sensing::BackgroundColours background_;
  sensing::ExposureTracker exposure_;  //!< frames are corrected to the light the background was learned in
  sensing::Objecter objecter_;
  sensing::ColourModels colours_;  //!< the foreground's colours, learned online
  std::optional<sensing::FaceDetector> face_;  //!< HeadDetector::kFace only
  std::optional<sensing::UserHead> last_face_;  //!< what the detector found on its last run
  VisionCounts counts_;
  std::optional<Eigen::Isometry3d> learned_from_;  //!< the camera pose of the last learning
  cv::Mat lab_, foreground_, skin_, skin_labels_, hand_skin_, hand_labels_, near_skin_, labels_;  //!< reused between frames
  bool any_skin_ = false;  //!< this frame has a skin region big enough for a hand or head
};

}  // namespace simrip
