#include "recorder/ingest_source.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <charconv>

#include "recorder/episode_meta.hpp"

namespace simrip {
namespace {

//! A number as it reads best in a message: the shortest text that reads back the same.
std::string Num(double value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;
  return std::string(text, end);
}

constexpr double kGripperSlack = 0.1;

bool AllFinite(std::span<const double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

EpisodeMeta IngestMeta(const IngestConfig& config) {
  EpisodeMeta meta = NewEpisodeMeta("ingest", 0, config.model, config.options);
  std::string stamp;
  for (char c : meta.started_at) {
    if (c != '-' && c != ':') stamp += c;
  }
  meta.episode_id = "ingest-" + stamp;
  return meta;
}

//! The arm with the camera where the calibration mounts it, if it says.
ArmModel ArmSeenThrough(ArmModel arm, const CameraCalibration& calibration) {
  if (calibration.X_HC) arm.camera.X_HC = *calibration.X_HC;
  return arm;
}

}  // namespace

render::Intrinsics DefaultHeadIntrinsics() {
  return render::IntrinsicsFromHorizontalFov(640, 480, ArmModel::Ripley().camera.horizontal_fov);
}

std::string_view IngestRejectionName(IngestRejection reason) {
  switch (reason) {
    case IngestRejection::kNotFinite: return "not_finite";
    case IngestRejection::kNegativeTime: return "negative_time";
    case IngestRejection::kTimeNotIncreasing: return "time_not_increasing";
    case IngestRejection::kSameTick: return "same_tick";
    case IngestRejection::kTooFarAhead: return "too_far_ahead";
    case IngestRejection::kJointCount: return "joint_count";
    case IngestRejection::kForceCount: return "force_count";
    case IngestRejection::kGripperRange: return "gripper_range";
    case IngestRejection::kFrame: return "frame";
    case IngestRejection::kStore: return "store";
  }
  return "store";
}

std::expected<std::unique_ptr<IngestSource>, StoreError> IngestSource::Create(const std::filesystem::path& out,
                                                                            const IngestConfig& config) {
  auto writer = EpisodeWriter::Create(out, IngestMeta(config));
  if (!writer) return std::unexpected(writer.error());
  return std::unique_ptr<IngestSource>(new IngestSource(config, std::move(*writer)));
}

IngestSource::IngestSource(const IngestConfig& config, std::unique_ptr<EpisodeWriter> writer)
    : config_(config),
      writer_(std::move(writer)),
      recorder_(config_.model, *writer_, config_.options),
      rectifier_(config_.calibration),
      perception_(config_.model, ArmSeenThrough(config_.arm, config_.calibration), PinholeOf(config_.calibration),
                  config_.perception) {}

std::expected<IngestedFrame, IngestError> IngestSource::Reject(IngestRejection reason, std::string message) {
  CountRejected(IngestRejectionName(reason));
  return std::unexpected(IngestError{reason, std::move(message)});
}

void IngestSource::CountRejected(std::string_view reason) {
  ++counts_.rejected;
  auto found = counts_.rejected_by.find(reason);
  if (found == counts_.rejected_by.end()) found = counts_.rejected_by.emplace(std::string(reason), 0).first;
  ++found->second;
}

std::optional<IngestError> IngestSource::Check(double t, std::span<const double> joints,
                                               std::optional<std::span<const double>> forces,
                                               std::optional<double> gripper, Tick& frame_tick) const {
  using R = IngestRejection;
  if (finished_) return IngestError{R::kStore, "the episode is finished; it takes no more frames"};
  if (joints.size() != static_cast<std::size_t>(kArmJoints)) {
    return IngestError{R::kJointCount, "joints has " + std::to_string(joints.size()) + " values; give exactly " +
                                           std::to_string(kArmJoints) + " joint angles in radians"};
  }
  if (forces && forces->size() != static_cast<std::size_t>(kArmJoints)) {
    return IngestError{R::kForceCount, "forces has " + std::to_string(forces->size()) + " values; give exactly " +
                                           std::to_string(kArmJoints) + " joint forces, or none"};
  }
  if (!std::isfinite(t)) return IngestError{R::kNotFinite, "the timestamp is not a finite number"};
  if (!AllFinite(joints)) return IngestError{R::kNotFinite, "a joint angle is NaN or infinite"};
  if (forces && !AllFinite(*forces)) return IngestError{R::kNotFinite, "a joint force is NaN or infinite"};
  if (gripper && !std::isfinite(*gripper)) return IngestError{R::kNotFinite, "the gripper is NaN or infinite"};
  // A noisy sensor reads a little past its ends; a value far past them is not a gripper reading.
  if (gripper && (*gripper < -kGripperSlack || *gripper > 1.0 + kGripperSlack)) {
    return IngestError{R::kGripperRange, "gripper=" + Num(*gripper) + " is outside 0 (open) .. 1 (closed)"};
  }
  if (t < 0.0) {
    return IngestError{R::kNegativeTime, "t=" + Num(t) + " is before the episode's start; give t >= 0" +
                                             (config_.t0 != 0.0 ? " after t0=" + Num(config_.t0) : std::string())};
  }
  if (last_t_ && t <= *last_t_) {
    return IngestError{R::kTimeNotIncreasing, "t=" + Num(t) + (t == *last_t_ ? " repeats" : " goes back before") +
                                                  " the previous frame's t=" + Num(*last_t_) +
                                                  "; timestamps must increase"};
  }
  const Tick now = recorder_.world().tick();
  const double dt = config_.model.dt_seconds();
  // Bounded in floating point first, so the integer arithmetic below cannot overflow.
  if (t / dt > static_cast<double>(now + config_.max_advance_ticks)) {
    return IngestError{R::kTooFarAhead, "t=" + Num(t) + " is more than " +
                                            Num(static_cast<double>(config_.max_advance_ticks) * dt) +
                                            " s after the model's time t=" + Num(static_cast<double>(now) * dt) +
                                            "; a frame may advance the world by at most that"};
  }
  // Whole nanoseconds first: floor(0.3 / 0.01) is 29 in floating point, 30 in time.
  const std::int64_t ns = std::llround(t * 1e9);
  frame_tick = ns / config_.model.dt.count() + 1;
  if (frame_tick <= now) {
    return IngestError{R::kSameTick, "t=" + Num(t) + " falls in tick " + std::to_string(frame_tick) +
                                         ", which the previous frame already drove; frames must be at least one " +
                                         Num(dt) + " s tick apart"};
  }
  return std::nullopt;
}

std::expected<IngestedFrame, IngestError> IngestSource::Accept(double frame_t, const cv::Mat& bgr,
                                                               std::span<const double> joints,
                                                               std::optional<std::span<const double>> forces,
                                                               std::optional<double> gripper) {
  // To the microsecond: an epoch time in a double carries a quarter microsecond of rounding,
  // which would move a frame at a tick's start into the tick before.
  const double t = std::round((frame_t - config_.t0) * 1e6) / 1e6;
  Tick frame_tick = 0;
  if (auto refused = Check(t, joints, forces, gripper, frame_tick)) {
    return Reject(refused->reason, std::move(refused->message));
  }
  auto rectified = rectifier_.Rectify(bgr);
  if (!rectified) return Reject(IngestRejection::kFrame, std::move(rectified.error()));
  JointVector sensed;
  RobotReading reading = held_;
  for (int i = 0; i < kArmJoints; ++i) {
    sensed[i] = joints[static_cast<std::size_t>(i)];
    reading.joints[i] = static_cast<float>(sensed[i]);
    if (forces) reading.forces[i] = static_cast<float>((*forces)[static_cast<std::size_t>(i)]);
  }
  if (gripper) reading.gripper = static_cast<float>(*gripper);

  // The ticks up to the frame's: proprioception held (an absent reading keeps the last), no observations.
  for (Tick tick = recorder_.world().tick() + 1; tick < frame_tick; ++tick) {
    if (auto stepped = recorder_.Step(TickInput{}); !stepped) return Reject(IngestRejection::kStore, stepped.error().message);
  }
  TickInput input;
  input.robot = reading;
  try {
    perception_.OnFrame(*rectified, sensed, recorder_.world().Save(), frame_tick, input);
  } catch (const std::invalid_argument& refused) {
    // Checked above, so only a Perception stricter than Check lands here (after the held ticks).
    return Reject(IngestRejection::kFrame, refused.what());
  }
  if (auto stepped = recorder_.Step(input); !stepped) return Reject(IngestRejection::kStore, stepped.error().message);
  last_t_ = t;
  held_ = reading;
  ++counts_.accepted;

  IngestedFrame done;
  done.frame_t = frame_t;
  done.tick = frame_tick;
  done.t = static_cast<double>(frame_tick) * config_.model.dt_seconds();
  done.observations = static_cast<std::int64_t>(input.observations.size());
  const WorldState state = recorder_.world().Save();
  done.objects = std::count_if(state.objects.begin(), state.objects.end(),
                               [](const ObjectState& object) { return object.status != ObjectStatus::kGone; });
  return done;
}

std::expected<void, StoreError> IngestSource::Finish() {
  if (finished_) return {};
  finished_ = true;
  return recorder_.Finish();
}

}  // namespace simrip
