// SimRip tests — IngestSource: a real robot's frames through the simulated camera's pipeline.
// The frames come from the simulated tabletop (tests/recorder/ingest_frames.hpp); the truth is
// read here only, never by the code under test.
#include "recorder/ingest_source.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "sensing/frame_decode.hpp"
#include "tests/recorded_episode.hpp"
#include "tests/recorder/distortion.hpp"
#include "tests/recorder/ingest_frames.hpp"
#include "world/codec.hpp"

namespace simrip {
namespace {

using testing::CapturePlantFrames;
using testing::Encode;
using testing::PlantFrame;
using testing::PlantFrames;
using testing::TempEpisodePath;

// Ticks 1, 11, ..., 301: the last tick is a frame's, so the truth after it is the model's moment.
constexpr Tick kTicks = 301;

const PlantFrames& CrowdFrames() {
  static const PlantFrames frames = CapturePlantFrames("crowd", 1, kTicks);
  return frames;
}

//! The frame after a round trip through `extension`'s encoder and the ingest decoder.
cv::Mat RoundTrip(const cv::Mat& bgr, const std::string& extension) {
  const std::vector<unsigned char> bytes = Encode(bgr, extension);
  auto decoded = sensing::DecodeFrame(std::span<const unsigned char>(bytes));
  if (!decoded) throw std::runtime_error(decoded.error().message);
  return decoded->bgr;
}

std::expected<IngestedFrame, IngestError> Feed(IngestSource& source, const PlantFrame& frame, const cv::Mat& bgr) {
  return source.Accept(frame.t, bgr, frame.joints, std::span<const double>(frame.forces), frame.gripper);
}

std::unique_ptr<IngestSource> MustCreate(const std::filesystem::path& path, const IngestConfig& config = {}) {
  auto source = IngestSource::Create(path, config);
  if (!source) throw std::runtime_error(source.error().message);
  return std::move(*source);
}

std::string FileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

//! How far the model stands from the truth: the largest distance from a true object in view to
//! the nearest believed one, and from a believed object to the nearest true one (1e9 when a
//! side is empty). Objects out of view cannot be known, so only those in view must be believed.
double WorstDistance(const WorldState& belief, const PlantFrames& truth) {
  std::vector<Eigen::Vector3d> believed;
  for (const ObjectState& object : belief.objects) {
    if (object.status == ObjectStatus::kGone) continue;
    believed.emplace_back(object.body.position[0], object.body.position[1], object.body.position[2]);
  }
  if (believed.empty()) return 1e9;
  double worst = 0.0;
  for (std::size_t i = 0; i < truth.truth.size(); ++i) {
    if (!truth.in_view[i]) continue;
    double best = 1e9;
    for (const Eigen::Vector3d& p : believed) best = std::min(best, (p - truth.truth[i].position).norm());
    worst = std::max(worst, best);
  }
  for (const Eigen::Vector3d& p : believed) {
    double best = 1e9;
    for (const ObjectTruth& true_object : truth.truth) best = std::min(best, (p - true_object.position).norm());
    worst = std::max(worst, best);
  }
  return worst;
}

std::size_t InView(const PlantFrames& truth) {
  return static_cast<std::size_t>(std::count(truth.in_view.begin(), truth.in_view.end(), true));
}

TEST(IngestSourceTest, DefaultCalibrationIsTheSimulatedHeadCamera) {
  const render::Intrinsics simulated = HeadCamera({}, ArmModel::Ripley(), 1).intrinsics();
  const render::Intrinsics ingest = DefaultHeadIntrinsics();
  EXPECT_EQ(ingest.width, 640);
  EXPECT_EQ(ingest.height, 480);
  EXPECT_EQ(ingest.width, simulated.width);
  EXPECT_EQ(ingest.height, simulated.height);
  EXPECT_EQ(ingest.fx, simulated.fx);
  EXPECT_EQ(ingest.fy, simulated.fy);
  EXPECT_EQ(ingest.cx, simulated.cx);
  EXPECT_EQ(ingest.cy, simulated.cy);
}

TEST(IngestSourceTest, PngFramesBuildAModelWithinACentimetreOfTheTruth) {
  const PlantFrames& plant = CrowdFrames();
  ASSERT_EQ(plant.frames.size(), 31u);
  ASSERT_EQ(plant.frames.back().tick, kTicks);
  TempEpisodePath db("ingest-png");
  auto source = MustCreate(db.path());
  for (const PlantFrame& frame : plant.frames) {
    const auto done = Feed(*source, frame, RoundTrip(frame.bgr, ".png"));
    ASSERT_TRUE(done.has_value()) << done.error().message;
    EXPECT_EQ(done->tick, frame.tick) << "t=" << frame.t;
  }
  EXPECT_EQ(source->world().tick(), kTicks);
  EXPECT_EQ(source->counts().accepted, 31);
  EXPECT_EQ(source->counts().rejected, 0);
  const WorldState belief = source->world().Save();
  ASSERT_GE(InView(plant), 10u) << "the crowd should mostly be in view";
  EXPECT_GE(belief.objects.size(), InView(plant));
  EXPECT_LE(belief.objects.size(), plant.truth.size());
  EXPECT_LT(WorstDistance(belief, plant), 0.01);
  ASSERT_TRUE(source->Finish().has_value());
  // The episode holds every tick, the held ones too.
  auto reader = EpisodeReader::Open(db.path());
  ASSERT_TRUE(reader.has_value());
  EXPECT_TRUE((*reader)->Finished());
  EXPECT_EQ((*reader)->LatestTick(), kTicks);
  EXPECT_EQ((*reader)->Inputs(1, kTicks).size(), static_cast<std::size_t>(kTicks));
  EXPECT_EQ((*reader)->meta().scenario, "ingest");
}

TEST(IngestSourceTest, JpegFramesBuildAModelWithinACentimetreOfTheTruth) {
  const PlantFrames& plant = CrowdFrames();
  TempEpisodePath db("ingest-jpeg");
  auto source = MustCreate(db.path());
  for (const PlantFrame& frame : plant.frames) {
    const auto done = Feed(*source, frame, RoundTrip(frame.bgr, ".jpg"));
    ASSERT_TRUE(done.has_value()) << done.error().message;
  }
  const WorldState belief = source->world().Save();
  EXPECT_GE(belief.objects.size(), InView(plant));
  EXPECT_LE(belief.objects.size(), plant.truth.size());
  EXPECT_LT(WorstDistance(belief, plant), 0.01);
}

//! Ingests the crowd's frames, each as `transform` makes it, with `config`; the model after them.
WorldState IngestCrowd(const IngestConfig& config, const std::function<cv::Mat(const cv::Mat&)>& transform,
                       double t_offset = 0.0) {
  TempEpisodePath db("ingest-camera");
  auto source = MustCreate(db.path(), config);
  for (const PlantFrame& frame : CrowdFrames().frames) {
    const auto done = source->Accept(frame.t + t_offset, transform(frame.bgr), frame.joints,
                                     std::span<const double>(frame.forces), frame.gripper);
    if (!done) throw std::runtime_error(done.error().message);
    if (done->tick != frame.tick) throw std::runtime_error("t=" + std::to_string(frame.t) + " drove another tick");
  }
  return source->world().Save();
}

TEST(IngestCameraTest, FramesOfTwiceTheCalibratedSizeBuildAModelWithinACentimetre) {
  const WorldState belief = IngestCrowd({}, [](const cv::Mat& bgr) {
    cv::Mat large;
    cv::resize(bgr, large, {1280, 960}, 0, 0, cv::INTER_LINEAR);
    return large;
  });
  EXPECT_GE(belief.objects.size(), InView(CrowdFrames()));
  EXPECT_LT(WorstDistance(belief, CrowdFrames()), 0.01);
}

TEST(IngestCameraTest, ADistortingLensWithItsCalibrationBuildsAModelWithinACentimetre) {
  const render::Intrinsics k = DefaultHeadIntrinsics();
  const cv::Matx33d matrix(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  const cv::Mat barrel = (cv::Mat_<double>(1, 5) << -0.3, 0.1, 0.0005, -0.0005, 0.0);
  const testing::Lens lens({k.width, k.height}, matrix, barrel);
  const auto through_the_lens = [&](const cv::Mat& bgr) { return lens.Record(bgr); };
  IngestConfig calibrated;
  calibrated.calibration.distortion.assign(barrel.begin<double>(), barrel.end<double>());
  const WorldState belief = IngestCrowd(calibrated, through_the_lens);
  EXPECT_GE(belief.objects.size(), InView(CrowdFrames()));
  const double calibrated_error = WorstDistance(belief, CrowdFrames());
  const double pinhole_error = WorstDistance(IngestCrowd({}, through_the_lens), CrowdFrames());
  std::printf("worst token: %.1f mm with the calibration, %.1f mm taken as a pinhole\n", 1e3 * calibrated_error,
              1e3 * pinhole_error);
  EXPECT_LT(calibrated_error, 0.01);
  // The same frames taken as a pinhole's put the tokens near the edges over a centimetre off.
  EXPECT_GT(pinhole_error, 0.01);
  EXPECT_GT(pinhole_error, 3.0 * calibrated_error);
}

TEST(IngestCameraTest, TheCalibrationsMountPlacesTheCamera) {
  const auto unchanged = [](const cv::Mat& bgr) { return bgr; };
  IngestConfig mounted;
  mounted.calibration.X_HC = ArmModel::Ripley().camera.X_HC;
  EXPECT_EQ(EncodeState(IngestCrowd(mounted, unchanged)), EncodeState(IngestCrowd({}, unchanged)));
  // A mount 3 cm to the side of where the camera truly is: the tokens are read 3 cm aside.
  mounted.calibration.X_HC->translation().y() += 0.03;
  EXPECT_GT(WorstDistance(IngestCrowd(mounted, unchanged), CrowdFrames()), 0.02);
}

TEST(IngestCameraTest, EpochTimestampsLessT0DriveTheSameTicks) {
  const auto unchanged = [](const cv::Mat& bgr) { return bgr; };
  IngestConfig epoch;
  epoch.t0 = 1766660000.123456;
  // IngestCrowd checks every frame's tick; the episode is the same, bit for bit.
  EXPECT_EQ(EncodeState(IngestCrowd(epoch, unchanged, epoch.t0)), EncodeState(IngestCrowd({}, unchanged)));
  TempEpisodePath db("ingest-t0");
  auto source = MustCreate(db.path(), epoch);
  const PlantFrame& first = CrowdFrames().frames.front();
  const auto early = source->Accept(epoch.t0 - 1.0, first.bgr, first.joints);
  ASSERT_FALSE(early.has_value());
  EXPECT_EQ(early.error().reason, IngestRejection::kNegativeTime);
  EXPECT_NE(early.error().message.find("t0="), std::string::npos) << early.error().message;
}

// The "same pipeline" claim: PNG is lossless, so ingesting the tabletop's frames must give the
// world the very observations the TabletopSource path gives it from the same camera.
TEST(IngestSourceTest, PngFramesGiveTheTabletopSourcesObservations) {
  const PlantFrames& plant = CrowdFrames();
  const WorldModel model;
  std::vector<TickInput> reference;
  {
    TabletopSource tabletop(MakeTabletopScenario("crowd", 1), 1, model, {});
    World world(model);
    std::vector<Event> events;
    for (Tick tick = 1; tick <= kTicks; ++tick) {
      reference.push_back(tabletop.InputFor(tick, world));
      world.Step(reference.back(), events);
    }
  }
  TempEpisodePath db("ingest-same");
  auto source = MustCreate(db.path());
  for (const PlantFrame& frame : plant.frames) {
    const cv::Mat decoded = RoundTrip(frame.bgr, ".png");
    ASSERT_EQ(cv::norm(decoded, frame.bgr, cv::NORM_INF), 0.0) << "PNG must be lossless";
    ASSERT_TRUE(Feed(*source, frame, decoded).has_value());
  }
  ASSERT_TRUE(source->Finish().has_value());
  auto reader = EpisodeReader::Open(db.path());
  ASSERT_TRUE(reader.has_value());
  const std::vector<Bytes> stored = (*reader)->Inputs(1, kTicks);
  ASSERT_EQ(stored.size(), reference.size());
  std::size_t observations = 0;
  for (std::size_t k = 0; k < stored.size(); ++k) {
    const auto input = DecodeInput(stored[k]);
    ASSERT_TRUE(input.has_value()) << input.error();
    SCOPED_TRACE("tick " + std::to_string(k + 1));
    EXPECT_EQ(input->observations, reference[k].observations);
    EXPECT_EQ(input->user_head, reference[k].user_head);
    observations += input->observations.size();
  }
  // Not vacuous: every object in view was reported, and tracked frame after frame.
  EXPECT_GE(observations, 10 * InView(plant));
}

class IngestRejectionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    source_ = MustCreate(db_.path());
    const PlantFrames& plant = CrowdFrames();
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(Feed(*source_, plant.frames[i], plant.frames[i].bgr).has_value());
    good_ = plant.frames[3];
  }

  //! Offers a frame that must be refused for `reason`, and checks that nothing moved.
  void ExpectRejected(IngestRejection reason, double t, const cv::Mat& bgr, std::vector<double> joints,
                      std::optional<std::vector<double>> forces, std::optional<double> gripper) {
    SCOPED_TRACE(std::string(IngestRejectionName(reason)));
    const Bytes state = EncodeState(source_->world().Save());
    const std::string file = FileBytes(db_.path());
    const std::string wal = FileBytes(db_.path().string() + "-wal");
    const std::int64_t frames = source_->perception().counts().frames;
    const std::int64_t rejected = source_->counts().rejected;
    std::optional<std::span<const double>> force_span;
    if (forces) force_span = std::span<const double>(*forces);
    const auto refused = source_->Accept(t, bgr, joints, force_span, gripper);
    ASSERT_FALSE(refused.has_value()) << "accepted into tick " << refused->tick;
    EXPECT_EQ(refused.error().reason, reason) << refused.error().message;
    EXPECT_FALSE(refused.error().message.empty());
    EXPECT_EQ(EncodeState(source_->world().Save()), state) << "the model changed";
    EXPECT_EQ(FileBytes(db_.path()), file) << "the episode file changed";
    EXPECT_EQ(FileBytes(db_.path().string() + "-wal"), wal) << "the episode's WAL changed";
    EXPECT_EQ(source_->perception().counts().frames, frames) << "perception saw the frame";
    EXPECT_EQ(source_->counts().rejected, rejected + 1);
  }

  std::vector<double> Joints() const { return {good_.joints.begin(), good_.joints.end()}; }
  std::vector<double> Forces() const { return {good_.forces.begin(), good_.forces.end()}; }

  TempEpisodePath db_{"ingest-reject"};
  std::unique_ptr<IngestSource> source_;
  PlantFrame good_;
};

TEST_F(IngestRejectionTest, EveryBadFrameIsRefusedWithItsReasonAndChangesNothing) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double t = good_.t;  // 0.3: the frames so far were at 0, 0.1, 0.2
  const cv::Mat& bgr = good_.bgr;
  using R = IngestRejection;
  ExpectRejected(R::kTimeNotIncreasing, 0.1, bgr, Joints(), Forces(), 0.0);  // backwards
  ExpectRejected(R::kTimeNotIncreasing, 0.2, bgr, Joints(), Forces(), 0.0);  // repeats
  ExpectRejected(R::kSameTick, 0.205, bgr, Joints(), Forces(), 0.0);         // tick 21 again
  ExpectRejected(R::kNegativeTime, -0.5, bgr, Joints(), Forces(), 0.0);
  ExpectRejected(R::kNotFinite, kNaN, bgr, Joints(), Forces(), 0.0);
  ExpectRejected(R::kNotFinite, kInf, bgr, Joints(), Forces(), 0.0);
  auto joints = Joints();
  joints[3] = kNaN;
  ExpectRejected(R::kNotFinite, t, bgr, joints, Forces(), 0.0);
  auto forces = Forces();
  forces[6] = -kInf;
  ExpectRejected(R::kNotFinite, t, bgr, Joints(), forces, 0.0);
  ExpectRejected(R::kNotFinite, t, bgr, Joints(), Forces(), kNaN);
  ExpectRejected(R::kGripperRange, t, bgr, Joints(), Forces(), 1.5);
  ExpectRejected(R::kJointCount, t, bgr, {0.1, 0.2, 0.3, 0.4, 0.5, 0.6}, Forces(), 0.0);
  ExpectRejected(R::kJointCount, t, bgr, {}, std::nullopt, std::nullopt);
  ExpectRejected(R::kForceCount, t, bgr, Joints(), std::vector<double>(8, 0.0), 0.0);
  ExpectRejected(R::kTooFarAhead, 60.3, bgr, Joints(), Forces(), 0.0);  // 6010 ticks ahead
  ExpectRejected(R::kTooFarAhead, 1e300, bgr, Joints(), Forces(), 0.0);
  cv::Mat wide;
  cv::resize(bgr, wide, cv::Size(640, 360));  // another aspect: not this camera
  ExpectRejected(R::kFrame, t, wide, Joints(), Forces(), 0.0);
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  ExpectRejected(R::kFrame, t, grey, Joints(), Forces(), 0.0);
  ExpectRejected(R::kFrame, t, cv::Mat(), Joints(), Forces(), 0.0);

  const IngestCounts& counts = source_->counts();
  EXPECT_EQ(counts.accepted, 3);
  EXPECT_EQ(counts.rejected, 18);
  EXPECT_EQ(counts.rejected_by.at("time_not_increasing"), 2);
  EXPECT_EQ(counts.rejected_by.at("not_finite"), 5);
  EXPECT_EQ(counts.rejected_by.at("frame"), 3);
  EXPECT_EQ(counts.rejected_by.at("too_far_ahead"), 2);
  EXPECT_EQ(counts.rejected_by.at("joint_count"), 2);

  // Refusals break nothing: the good frame still goes in, at its own tick; so does one 59 s on.
  const auto accepted = Feed(*source_, good_, good_.bgr);
  ASSERT_TRUE(accepted.has_value()) << accepted.error().message;
  EXPECT_EQ(accepted->tick, 31);
  EXPECT_NEAR(accepted->t, 0.31, 1e-12);
  EXPECT_EQ(accepted->frame_t, 0.3);
  const auto later = source_->Accept(59.3, good_.bgr, good_.joints);  // forces and gripper held
  ASSERT_TRUE(later.has_value()) << later.error().message;
  EXPECT_EQ(later->tick, 5931);
  EXPECT_EQ(source_->world().tick(), 5931);
  EXPECT_EQ(source_->counts().accepted, 5);
}

TEST_F(IngestRejectionTest, AFinishedEpisodeTakesNoMoreFrames) {
  ASSERT_TRUE(source_->Finish().has_value());
  const auto refused = Feed(*source_, good_, good_.bgr);
  ASSERT_FALSE(refused.has_value());
  EXPECT_EQ(refused.error().reason, IngestRejection::kStore);
}

TEST_F(IngestRejectionTest, RejectionsCountedFromOutsideShareTheTally) {
  source_->CountRejected("corrupt");
  source_->CountRejected("corrupt");
  source_->CountRejected("bad_parameter");
  EXPECT_EQ(source_->counts().rejected, 3);
  EXPECT_EQ(source_->counts().rejected_by.at("corrupt"), 2);
  EXPECT_EQ(source_->counts().rejected_by.at("bad_parameter"), 1);
}

}  // namespace
}  // namespace simrip
