// SimRip — a real robot's frames as the mental model's input: each camera frame, with its
// timestamp and the joint angles sensed when it was taken, drives one tick of the world
// through the very perception the simulated tabletop uses (perception/perception.hpp); the
// ticks between two frames step with the proprioception held. Every frame is checked before
// anything moves, so a rejected frame leaves the model and the episode as they were.
#pragma once

#include <cstdint>
#include <expected>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <opencv2/core.hpp>

#include "perception/perception.hpp"
#include "recorder/camera_calibration.hpp"
#include "recorder/recorder.hpp"
#include "robot/arm_model.hpp"

namespace simrip {

//! The head camera's calibration when none is given: 640x480 with Ripley's horizontal field of
//! view, as the simulated head camera computes it (plant/head_camera.cpp), so simulated and
//! ingested frames see through the same lens. Ingest does not link plant/; a test checks the two agree.
render::Intrinsics DefaultHeadIntrinsics();

struct IngestConfig {
  WorldModel model;
  RecorderOptions options;
  ArmModel arm = ArmModel::Ripley();
  //! The camera's lens (and, if it gives one, its mount on the head, which then replaces the
  //! arm's): frames are rectified to its pinhole before perception.
  CameraCalibration calibration = PinholeCalibration(DefaultHeadIntrinsics());
  //! Subtracted from every frame's time: 0 for times since the episode start, the start's
  //! time for timestamps in seconds since the epoch.
  double t0 = 0.0;
  PerceptionConfig perception;
  //! The most ticks one frame may advance the world: 60 s, so a hostile timestamp cannot make
  //! the server step for hours.
  Tick max_advance_ticks = 6000;
};

//! Why a frame was refused. Names (IngestRejectionName) are what /v1/health counts by.
enum class IngestRejection : std::uint8_t {
  kNotFinite,          //!< "not_finite": NaN or infinity in the time, joints, forces or gripper
  kNegativeTime,       //!< "negative_time": before the episode's start
  kTimeNotIncreasing,  //!< "time_not_increasing": at or before the previous frame's time
  kSameTick,           //!< "same_tick": later, but in a tick a frame already drove
  kTooFarAhead,        //!< "too_far_ahead": more than max_advance_ticks past the world's tick
  kJointCount,         //!< "joint_count": not exactly 7 joint angles
  kForceCount,         //!< "force_count": forces given, but not exactly 7
  kGripperRange,       //!< "gripper_range": gripper outside 0 (open) .. 1 (closed), ± 0.1 of sensor noise
  kFrame,              //!< "frame": the image is not CV_8UC3, or not of the calibration's aspect
  kStore,              //!< "store": the episode file failed; the frame may be partly stored
};

std::string_view IngestRejectionName(IngestRejection reason);

struct IngestError {
  IngestRejection reason;
  std::string message;  //!< one line: what was wrong with this frame and what is expected
};

//! One accepted frame's outcome.
struct IngestedFrame {
  double frame_t = 0.0;  //!< the frame's timestamp, as given
  Tick tick = 0;         //!< the step it drove: floor(frame_t / dt) + 1
  double t = 0.0;        //!< the time of the state that step produced: tick × dt
  std::int64_t observations = 0;  //!< what perception told the world from this frame
  std::int64_t objects = 0;       //!< objects in the model after the step, gone ones left out
};

//! What ingest has done so far, rejections by reason name (including reasons counted from
//! outside with CountRejected, such as an undecodable image).
struct IngestCounts {
  std::int64_t accepted = 0;
  std::int64_t rejected = 0;
  std::map<std::string, std::int64_t, std::less<>> rejected_by;
};

//! Owns the episode's writer and recorder. Not thread-safe: callers serialise Accept.
class IngestSource {
 public:
  //! Creates the new episode file `out` (it must not exist) and the world at tick 0.
  static std::expected<std::unique_ptr<IngestSource>, StoreError> Create(const std::filesystem::path& out,
                                                                         const IngestConfig& config = {});

  //! Feeds one frame taken at `t` seconds (since the episode start, or since the epoch with
  //! `t0` set): BGR `bgr` of the calibration's aspect, the 7 `joints`
  //! (radians) sensed then, optionally the 7 joint `forces` (N·m) and the `gripper` (0 open ..
  //! 1 closed; both held from the last frame that gave them, 0 at first). Never throws for a
  //! bad frame: the reason comes back and nothing has changed.
  std::expected<IngestedFrame, IngestError> Accept(double t, const cv::Mat& bgr, std::span<const double> joints,
                                                   std::optional<std::span<const double>> forces = std::nullopt,
                                                   std::optional<double> gripper = std::nullopt);

  //! Counts a frame refused before it reached Accept (an undecodable image, a bad request).
  void CountRejected(std::string_view reason);

  //! Commits what is pending and marks the episode finished; Accept refuses frames after it.
  std::expected<void, StoreError> Finish();

  const World& world() const { return recorder_.world(); }
  const IngestCounts& counts() const { return counts_; }
  const Perception& perception() const { return perception_; }
  const IngestConfig& config() const { return config_; }
  Tick committed_tick() const { return recorder_.committed_tick(); }

 private:
  IngestSource(const IngestConfig& config, std::unique_ptr<EpisodeWriter> writer);
  std::expected<IngestedFrame, IngestError> Reject(IngestRejection reason, std::string message);
  //! `t` is the episode's time, t0 taken off.
  std::optional<IngestError> Check(double t, std::span<const double> joints,
                                   std::optional<std::span<const double>> forces, std::optional<double> gripper,
                                   Tick& frame_tick) const;

  IngestConfig config_;
  std::unique_ptr<EpisodeWriter> writer_;
  Recorder recorder_;
  FrameRectifier rectifier_;
  Perception perception_;
  std::optional<double> last_t_;
  RobotReading held_;  //!< forces and gripper carried over to frames that omit them
  bool finished_ = false;
  IngestCounts counts_;
};

}  // namespace simrip
