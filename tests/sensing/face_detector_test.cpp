// SimRip — the Haar face detector on drawn faces: no Debian package we install ships a photo
// of a face, so the tests draw one the stock frontal cascade finds (an oval with hair, eye
// sockets, brows, a lit nose bridge and a mouth), where a known head point projects, at the
// size a 0.15 m face has at its depth; then noise and clutter with no face, two faces, faces
// of the wrong size for their depth, and bad input.
#include "sensing/face_detector.hpp"
#include "tests/sensing/drawn_face.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace simrip::sensing {
namespace {

using testing::DrawFace;

//! One detector for every test: loading the cascade takes tens of milliseconds.
const FaceDetector& Detector() {
  static const FaceDetector detector;
  return detector;
}


//! Camera noise: σ levels per channel, signed.
cv::Mat Noisy(const cv::Mat& bgr, double sd, std::uint64_t seed) {
  cv::Mat noise(bgr.size(), CV_16SC3), sum, out;
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(sd));
  bgr.convertTo(sum, CV_16SC3);
  sum += noise;
  sum.convertTo(out, CV_8UC3);
  return out;
}

//! The robot's camera at its side of the table, looking across it at the far side's middle
//! seat; the table top's colour behind whatever the tests draw.
struct Scene {
  render::Intrinsics k = render::IntrinsicsFromHorizontalFov(640, 480, 1.0);
  Eigen::Isometry3d X_WC = *render::LookAt({-0.5, 0.0, 0.6}, {0.75, 0.0, 0.35});
  cv::Mat bgr{480, 640, CV_8UC3, cv::Scalar(105, 140, 170)};

  cv::Point2d Pixel(const Eigen::Vector3d& p_W) const {
    const Eigen::Vector2d uv = *render::Project({k, X_WC}, p_W);
    return {uv.x(), uv.y()};
  }
  double PixelsAcross(const Eigen::Vector3d& p_W, double metres) const {
    return k.fx * metres / (X_WC.inverse() * p_W).z();
  }
  //! A face `width` metres across (as the cascade's box) whose head centre is p_W.
  void Face(const Eigen::Vector3d& p_W, double width = 0.15) { DrawFace(bgr, Pixel(p_W), PixelsAcross(p_W, width)); }
  cv::Mat Frame(std::uint64_t seed = 5) const { return Noisy(bgr, 3.0, seed); }
};

//! A point of the default surface (the cylinder about W's y axis) at height z and offset y.
Eigen::Vector3d OnSurface(double y, double z) {
  const double radius = HeadSurface{}.radius;
  return {std::sqrt(radius * radius - z * z), y, z};
}

TEST(FaceDetectorTest, TheDrawnFaceIsFoundAtEverySizeAndPlace) {
  // The helper's own contract, which the other tests lean on: one box, where and as large as
  // asked, from a face at the far edge of the search (≈ 2.5 m) to one close up.
  const Scene scene;
  cv::RNG rng(11);
  for (int i = 0; i < 8; ++i) {
    const double box = 40.0 + 30.0 * i;
    const cv::Point2d centre(rng.uniform(box / 2 + 5, 635 - box / 2), rng.uniform(box / 2 + 5, 475 - box / 2));
    cv::Mat bgr = scene.bgr.clone();
    DrawFace(bgr, centre, box);
    const auto found = Detector().Candidates(Noisy(bgr, 3.0, i), scene.k, scene.X_WC);
    ASSERT_EQ(found.size(), 1u) << "box " << box << " at " << centre;
    const cv::Rect& r = found[0].region.box;
    EXPECT_NEAR(found[0].region.centroid.x, centre.x, 0.03 * box) << box;
    EXPECT_NEAR(found[0].region.centroid.y, centre.y, 0.03 * box) << box;
    EXPECT_NEAR(r.width, box, 0.1 * box) << box;
    EXPECT_EQ(r.width, r.height);
    EXPECT_EQ(found[0].region.area, r.area());
    EXPECT_NEAR(found[0].region.centroid.x, r.x + (r.width - 1) / 2.0, 1e-9);
  }
}

TEST(FaceDetectorTest, AFaceProjectsOntoItsHeadPoint) {
  // The middle seat, seats to either side, and a taller user: all on the default surface,
  // all ≈ 1.25–1.35 m from the camera, where 0.15 m is ≈ 65–70 pixels.
  for (const Eigen::Vector3d& head : {OnSurface(0.0, 0.35), OnSurface(0.3, 0.35), OnSurface(-0.25, 0.35),
                                      OnSurface(0.1, 0.45)}) {
    Scene scene;
    scene.Face(head);
    const auto found = Detector().Find(scene.Frame(), scene.k, scene.X_WC);
    ASSERT_TRUE(found.has_value()) << head.transpose();
    // Measured over 180 such faces: ≤ 3.3 mm off, the width within 5.2 %.
    EXPECT_LT((found->p_W - head).norm(), 0.01) << found->p_W.transpose() << " for " << head.transpose();
    EXPECT_NEAR(found->diameter, 0.15, 0.015) << head.transpose();
    const cv::Point2d uv = scene.Pixel(head);
    EXPECT_TRUE(found->region.box.contains(cv::Point(static_cast<int>(uv.x), static_cast<int>(uv.y))));
    EXPECT_EQ(found->region.box.area(), found->region.area);
  }
}

TEST(FaceDetectorTest, AnUnderexposedFaceIsFoundOnceEqualised) {
  // A tenth of the light: the face spans a few grey levels, too few for the cascade's
  // features until the histogram is stretched (measured: found 0 of 6 times unequalised).
  const Eigen::Vector3d head = OnSurface(0.1, 0.35);
  Scene scene;
  scene.Face(head);
  cv::Mat dim;
  scene.bgr.convertTo(dim, CV_8UC3, 0.1);
  const auto found = Detector().Find(Noisy(dim, 1.0, 9), scene.k, scene.X_WC);
  ASSERT_TRUE(found.has_value());
  EXPECT_LT((found->p_W - head).norm(), 0.03) << found->p_W.transpose();
}

TEST(FaceDetectorTest, NoiseAndATableWithDiscsHaveNoFace) {
  const Scene scene;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    cv::Mat noise(480, 640, CV_8UC3);
    cv::RNG(seed).fill(noise, cv::RNG::UNIFORM, cv::Scalar::all(0), cv::Scalar::all(256));
    EXPECT_TRUE(Detector().Candidates(noise, scene.k, scene.X_WC).empty()) << "noise " << seed;

    // Discs the size of the objects and the head in the skin detector's world, one skin-toned.
    cv::Mat table = scene.bgr.clone();
    cv::RNG rng(seed);
    for (int i = 0; i < 12; ++i) {
      const cv::Scalar colour = i == 0 ? cv::Scalar(138, 172, 224)
                                       : cv::Scalar(rng.uniform(0, 256), rng.uniform(0, 256), rng.uniform(0, 256));
      cv::circle(table, cv::Point(rng.uniform(0, 640), rng.uniform(0, 480)), rng.uniform(8, 60), colour, cv::FILLED,
                 cv::LINE_AA);
    }
    EXPECT_FALSE(Detector().Find(Noisy(table, 3.0, seed), scene.k, scene.X_WC).has_value()) << "table " << seed;
  }
}

TEST(FaceDetectorTest, OfTwoFacesTheLargerWins) {
  const Eigen::Vector3d left = OnSurface(0.3, 0.35), right = OnSurface(-0.3, 0.35);
  for (const bool left_larger : {true, false}) {
    Scene scene;
    scene.Face(left, left_larger ? 0.18 : 0.125);
    scene.Face(right, left_larger ? 0.125 : 0.18);
    const cv::Mat frame = scene.Frame();
    const auto candidates = Detector().Candidates(frame, scene.k, scene.X_WC);
    ASSERT_EQ(candidates.size(), 2u) << "both faces must be found for the choice to mean anything";
    ASSERT_TRUE(Detector().Plausible(candidates[0]) && Detector().Plausible(candidates[1]));
    const auto found = Detector().Find(frame, scene.k, scene.X_WC);
    ASSERT_TRUE(found.has_value());
    const Eigen::Vector3d& larger = left_larger ? left : right;
    EXPECT_LT((found->p_W - larger).norm(), 0.03) << found->p_W.transpose();
    EXPECT_NEAR(found->diameter, 0.18, 0.02);
  }
}

TEST(FaceDetectorTest, AFaceOfTheWrongSizeForItsDepthIsRejected) {
  const Eigen::Vector3d head = OnSurface(0.0, 0.35);
  {
    // A face as large in the image as a 0.4 m one at the seat: a poster, or a face much
    // nearer than the surface. The cascade finds it; the size rule refuses it.
    Scene scene;
    scene.Face(head, 0.4);
    const cv::Mat frame = scene.Frame();
    const auto candidates = Detector().Candidates(frame, scene.k, scene.X_WC);
    ASSERT_EQ(candidates.size(), 1u);
    EXPECT_NEAR(candidates[0].diameter, 0.4, 0.04);
    EXPECT_FALSE(Detector().Plausible(candidates[0]));
    EXPECT_FALSE(Detector().Find(frame, scene.k, scene.X_WC).has_value());
  }
  {
    // A face 0.085 m across at the seat (≈ 39 px: a photo held up, or a face far beyond the
    // surface): found, refused.
    Scene scene;
    scene.Face(head, 0.085);
    const cv::Mat frame = scene.Frame();
    const auto candidates = Detector().Candidates(frame, scene.k, scene.X_WC);
    ASSERT_EQ(candidates.size(), 1u);
    EXPECT_LT(candidates[0].diameter, 0.15 / Detector().config().width_tolerance);
    EXPECT_FALSE(Detector().Find(frame, scene.k, scene.X_WC).has_value());
  }
  {
    // The refused face is larger than the user's, and does not hide it.
    Scene scene;
    scene.Face(OnSurface(0.3, 0.35), 0.4);
    scene.Face(OnSurface(-0.3, 0.35));
    const auto found = Detector().Find(scene.Frame(), scene.k, scene.X_WC);
    ASSERT_TRUE(found.has_value());
    EXPECT_LT((found->p_W - OnSurface(-0.3, 0.35)).norm(), 0.03) << found->p_W.transpose();
  }
}

TEST(FaceDetectorTest, BadFramesAndConfigsThrow) {
  Scene scene;
  scene.Face(OnSurface(0.0, 0.35));
  const cv::Mat frame = scene.Frame();
  const FaceDetector& detector = Detector();
  EXPECT_THROW(detector.Find(cv::Mat(), scene.k, scene.X_WC), std::invalid_argument) << "empty";
  cv::Mat grey;
  cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
  EXPECT_THROW(detector.Find(grey, scene.k, scene.X_WC), std::invalid_argument) << "CV_8UC1";
  cv::Mat bgra;
  cv::cvtColor(frame, bgra, cv::COLOR_BGR2BGRA);
  EXPECT_THROW(detector.Find(bgra, scene.k, scene.X_WC), std::invalid_argument) << "CV_8UC4";
  cv::Mat wide;
  frame.convertTo(wide, CV_16UC3);
  EXPECT_THROW(detector.Find(wide, scene.k, scene.X_WC), std::invalid_argument) << "CV_16UC3";
  cv::Mat half;
  cv::resize(frame, half, cv::Size(320, 240));
  EXPECT_THROW(detector.Find(half, scene.k, scene.X_WC), std::invalid_argument) << "not the camera's size";
  EXPECT_THROW(detector.Candidates(half, scene.k, scene.X_WC), std::invalid_argument);
  EXPECT_TRUE(detector.Find(frame, scene.k, scene.X_WC).has_value()) << "the same frame, well formed, has a face";

  const auto with = [](auto change) {
    FaceDetectorConfig config;
    change(config);
    return config;
  };
  EXPECT_THROW(FaceDetector(with([](auto& c) { c.scale_factor = 1.0; })), std::invalid_argument);
  EXPECT_THROW(FaceDetector(with([](auto& c) { c.min_neighbours = -1; })), std::invalid_argument);
  EXPECT_THROW(FaceDetector(with([](auto& c) { c.min_size = 0; })), std::invalid_argument);
  EXPECT_THROW(FaceDetector(with([](auto& c) { c.min_size = 400; })), std::invalid_argument);
  EXPECT_THROW(FaceDetector(with([](auto& c) { c.face_width = 0.0; })), std::invalid_argument);
  EXPECT_THROW(FaceDetector(with([](auto& c) { c.width_tolerance = 0.9; })), std::invalid_argument);
  EXPECT_NO_THROW(FaceDetector(with([](auto& c) { c.min_size = c.max_size; })));
}

TEST(FaceDetectorTest, AMissingOrBrokenCascadeThrowsNamingTheFile) {
  EXPECT_TRUE(std::filesystem::exists(DefaultFaceCascade())) << DefaultFaceCascade();
  const auto message = [](const std::string& path) -> std::string {
    FaceDetectorConfig config;
    config.cascade = path;
    try {
      FaceDetector detector(config);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  const std::string missing = "/nonexistent/no_such_cascade.xml";
  EXPECT_NE(message(missing).find(missing), std::string::npos) << message(missing);

  const std::filesystem::path broken =
      std::filesystem::temp_directory_path() / ("simrip_broken_cascade_" + std::to_string(::getpid()) + ".xml");
  std::ofstream(broken) << "<?xml version=\"1.0\"?>\n<opencv_storage><cascade>not a cascade</cascade>\n";
  EXPECT_NE(message(broken.string()).find(broken.string()), std::string::npos) << message(broken.string());
  std::filesystem::remove(broken);
}

}  // namespace
}  // namespace simrip::sensing
