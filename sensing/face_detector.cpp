// SimRip — the Haar face detector: grey, equalised, detectMultiScale, and each box's ray cut
// with the surface around the table, sized at that depth.
#include "sensing/face_detector.hpp"

#include <algorithm>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <utility>

#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#ifndef SIMRIP_FACE_CASCADE
#error "SIMRIP_FACE_CASCADE (the path of haarcascade_frontalface_default.xml) comes from CMake"
#endif

namespace simrip::sensing {

struct FaceDetector::Cascade {
  std::mutex mutex;  // detectMultiScale writes the classifier's scratch buffers
  cv::CascadeClassifier classifier;
};

std::string DefaultFaceCascade() { return SIMRIP_FACE_CASCADE; }

FaceDetector::FaceDetector(FaceDetectorConfig config)
    : config_(std::move(config)), cascade_(std::make_unique<Cascade>()) {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("FaceDetector: " + what); };
  if (!(config_.scale_factor > 1.0)) fail("scale_factor must exceed 1");
  if (config_.min_neighbours < 0) fail("min_neighbours must not be negative");
  if (config_.min_size < 1 || config_.min_size > config_.max_size) fail("need 1 <= min_size <= max_size");
  if (!(config_.face_width > 0.0)) fail("face_width must be positive");
  if (!(config_.width_tolerance >= 1.0)) fail("width_tolerance must be at least 1");
  // Checked first: load() would only log "can't open" to stderr and return false.
  std::error_code error;
  if (!std::filesystem::is_regular_file(config_.cascade, error)) fail("no face cascade file '" + config_.cascade + "'");
  // load() reports a malformed file by returning false, or by throwing cv::Exception from the
  // XML parser: the same failure to the caller.
  bool loaded = false;
  try {
    loaded = cascade_->classifier.load(config_.cascade);
  } catch (const cv::Exception&) {
    loaded = false;
  }
  if (!loaded || cascade_->classifier.empty()) {
    fail("'" + config_.cascade + "' is not a cascade file OpenCV can load");
  }
}

FaceDetector::~FaceDetector() = default;
FaceDetector::FaceDetector(FaceDetector&&) noexcept = default;
FaceDetector& FaceDetector::operator=(FaceDetector&&) noexcept = default;

std::vector<UserHead> FaceDetector::Candidates(const cv::Mat& bgr, const render::Intrinsics& intrinsics,
                                               const Eigen::Isometry3d& X_WC) const {
  if (bgr.empty() || bgr.type() != CV_8UC3) {
    throw std::invalid_argument("FaceDetector: the frame must be 8-bit BGR (CV_8UC3)");
  }
  if (bgr.cols != intrinsics.width || bgr.rows != intrinsics.height) {
    throw std::invalid_argument("FaceDetector: the frame's size differs from the camera's");
  }
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  cv::equalizeHist(grey, grey);
  std::vector<cv::Rect> boxes;
  {
    const std::lock_guard lock(cascade_->mutex);
    cascade_->classifier.detectMultiScale(grey, boxes, config_.scale_factor, config_.min_neighbours, 0,
                                          cv::Size(config_.min_size, config_.min_size),
                                          cv::Size(config_.max_size, config_.max_size));
  }
  std::stable_sort(boxes.begin(), boxes.end(),
                   [](const cv::Rect& a, const cv::Rect& b) { return a.area() > b.area(); });

  const Eigen::Isometry3d X_CW = X_WC.inverse();
  std::vector<UserHead> candidates;
  for (const cv::Rect& box : boxes) {
    // Pixel centres at integers: the box's columns x … x + w − 1 centre on x + (w − 1) / 2.
    const cv::Point2d centre(box.x + (box.width - 1) / 2.0, box.y + (box.height - 1) / 2.0);
    const Eigen::Vector3d ray_C = render::PixelRay(intrinsics, centre.x, centre.y);
    const auto p_W = RayOnSurface(config_.surface, X_WC.translation(), X_WC.linear() * ray_C);
    if (!p_W) continue;
    // A width across the image at depth z_C spans width · z_C / fx metres.
    const double depth = (X_CW * *p_W).z();
    UserHead head;
    head.p_W = *p_W;
    head.diameter = box.width * depth / intrinsics.fx;
    head.region.box = box;
    head.region.area = box.area();
    head.region.centroid = centre;
    candidates.push_back(head);
  }
  return candidates;
}

bool FaceDetector::Plausible(const UserHead& candidate) const {
  return candidate.diameter >= config_.face_width / config_.width_tolerance &&
         candidate.diameter <= config_.face_width * config_.width_tolerance;
}

std::optional<UserHead> FaceDetector::Find(const cv::Mat& bgr, const render::Intrinsics& intrinsics,
                                           const Eigen::Isometry3d& X_WC) const {
  for (const UserHead& candidate : Candidates(bgr, intrinsics, X_WC)) {
    if (Plausible(candidate)) return candidate;  // largest first
  }
  return std::nullopt;
}

}  // namespace simrip::sensing
