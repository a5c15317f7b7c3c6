#include "recorder/camera_calibration.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace simrip {
namespace {

//! Frames whose width-to-height ratio is within this fraction of the calibration's are the
//! same camera at another resolution.
constexpr double kAspectTolerance = 0.01;

//! The largest frame side a calibration may claim, pixels: beyond any camera's sensor.
constexpr int kMaxSide = 16384;

bool AllFinite(const cv::Mat& m) { return cv::checkRange(m); }

std::expected<int, std::string> ReadSide(const cv::FileStorage& file, const char* key) {
  const cv::FileNode node = file[key];
  if (node.empty()) return std::unexpected(std::string("\"") + key + "\" is missing: the frames' size in pixels");
  if (!node.isInt()) return std::unexpected(std::string("\"") + key + "\" must be a whole number of pixels");
  const int side = static_cast<int>(node);
  if (side < 16 || side > kMaxSide) {
    return std::unexpected(std::string("\"") + key + "\" is " + std::to_string(side) + "; it must be 16 to " +
                           std::to_string(kMaxSide) + " pixels");
  }
  return side;
}

std::expected<cv::Mat, std::string> ReadMatrix(const cv::FileStorage& file, const char* key) {
  cv::Mat m;
  try {
    file[key] >> m;
  } catch (const cv::Exception&) {
    return std::unexpected(std::string("\"") + key + "\" is not a matrix (!!opencv-matrix with rows, cols, dt, data)");
  }
  if (m.empty()) return m;
  m.convertTo(m, CV_64F);
  if (!AllFinite(m)) return std::unexpected(std::string("\"") + key + "\" holds a value that is not a finite number");
  return m;
}

std::expected<Eigen::Isometry3d, std::string> RigidTransform(const cv::Mat& m) {
  if (m.rows != 4 || m.cols != 4) return std::unexpected("\"head_to_camera\" must be a 4x4 matrix");
  Eigen::Matrix4d t;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) t(r, c) = m.at<double>(r, c);
  }
  const Eigen::Matrix3d rotation = t.topLeftCorner<3, 3>();
  const bool rigid = (rotation * rotation.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-6 &&
                     rotation.determinant() > 0.0 && t.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1));
  if (!rigid) {
    return std::unexpected("\"head_to_camera\" must be a rotation and a translation (rows of the rotation orthonormal, last row 0 0 0 1)");
  }
  if (t.topRightCorner<3, 1>().norm() > 1.0) {
    return std::unexpected("\"head_to_camera\" puts the camera more than 1 m from the head");
  }
  Eigen::Isometry3d X_HC = Eigen::Isometry3d::Identity();
  X_HC.linear() = rotation;
  X_HC.translation() = t.topRightCorner<3, 1>();
  return X_HC;
}

}  // namespace

CameraCalibration PinholeCalibration(const render::Intrinsics& k) {
  CameraCalibration calibration;
  calibration.size = {k.width, k.height};
  calibration.camera_matrix = cv::Matx33d(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  return calibration;
}

std::expected<CameraCalibration, std::string> ReadCalibration(const std::filesystem::path& path) {
  const std::string where = path.string() + ": ";
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) return std::unexpected(where + "cannot read the calibration file");
  cv::FileStorage file;
  try {
    if (!file.open(path.string(), cv::FileStorage::READ)) return std::unexpected(where + "cannot read the calibration file");
  } catch (const cv::Exception& error) {
    return std::unexpected(where + "not a calibration file OpenCV can read (YAML, XML or JSON): " + error.err);
  }
  CameraCalibration calibration;
  const auto width = ReadSide(file, "image_width");
  if (!width) return std::unexpected(where + width.error());
  const auto height = ReadSide(file, "image_height");
  if (!height) return std::unexpected(where + height.error());
  calibration.size = {*width, *height};

  const auto matrix = ReadMatrix(file, "camera_matrix");
  if (!matrix) return std::unexpected(where + matrix.error());
  if (matrix->rows != 3 || matrix->cols != 3) return std::unexpected(where + "\"camera_matrix\" must be a 3x3 matrix");
  const cv::Matx33d k(*matrix);
  if (!(k(0, 0) > 0.0 && k(1, 1) > 0.0) || k(1, 0) != 0.0 || k(2, 0) != 0.0 || k(2, 1) != 0.0 || k(2, 2) != 1.0) {
    return std::unexpected(where + "\"camera_matrix\" must be fx 0 cx; 0 fy cy; 0 0 1 with fx, fy > 0");
  }
  if (k(0, 1) != 0.0) return std::unexpected(where + "\"camera_matrix\" has a skew; SimRip's pinhole has none");
  if (k(0, 2) < 0.0 || k(0, 2) > *width || k(1, 2) < 0.0 || k(1, 2) > *height) {
    return std::unexpected(where + "\"camera_matrix\" puts the principal point outside the image");
  }
  calibration.camera_matrix = k;

  const auto distortion = ReadMatrix(file, "distortion_coefficients");
  if (!distortion) return std::unexpected(where + distortion.error());
  if (!distortion->empty()) {
    const int count = static_cast<int>(distortion->total());
    if ((distortion->rows != 1 && distortion->cols != 1) ||
        (count != 4 && count != 5 && count != 8 && count != 12 && count != 14)) {
      return std::unexpected(where + "\"distortion_coefficients\" must be a row of 4, 5, 8, 12 or 14 numbers");
    }
    calibration.distortion.assign(distortion->begin<double>(), distortion->end<double>());
  }

  const auto mount = ReadMatrix(file, "head_to_camera");
  if (!mount) return std::unexpected(where + mount.error());
  if (!mount->empty()) {
    auto X_HC = RigidTransform(*mount);
    if (!X_HC) return std::unexpected(where + X_HC.error());
    calibration.X_HC = *X_HC;
  }
  return calibration;
}

render::Intrinsics PinholeOf(const CameraCalibration& calibration) {
  const cv::Matx33d& k = calibration.camera_matrix;
  return {calibration.size.width, calibration.size.height, k(0, 0), k(1, 1), k(0, 2), k(1, 2)};
}

FrameRectifier::FrameRectifier(CameraCalibration calibration)
    : calibration_(std::move(calibration)),
      distorted_(std::any_of(calibration_.distortion.begin(), calibration_.distortion.end(),
                             [](double c) { return c != 0.0; })) {}

std::expected<cv::Mat, std::string> FrameRectifier::Rectify(const cv::Mat& bgr) {
  const cv::Size want = calibration_.size;
  if (bgr.empty() || bgr.type() != CV_8UC3) {
    return std::unexpected("the frame is " + std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) +
                           " and not 8-bit 3-channel; colour frames are expected");
  }
  const double aspect = static_cast<double>(bgr.cols) / bgr.rows;
  const double calibrated = static_cast<double>(want.width) / want.height;
  if (std::abs(aspect / calibrated - 1.0) > kAspectTolerance) {
    return std::unexpected("the frame is " + std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) +
                           "; the camera is calibrated for " + std::to_string(want.width) + "x" +
                           std::to_string(want.height) + " frames, and another size must keep that aspect");
  }
  if (bgr.size() == want && !distorted_) return bgr;
  if (!distorted_) {
    cv::Mat resized;
    cv::resize(bgr, resized, want, 0.0, 0.0, bgr.cols > want.width ? cv::INTER_AREA : cv::INTER_LINEAR);
    return resized;
  }
  MakeMapsFor(bgr.size());
  cv::Mat rectified;
  // Replicated borders: black at the edges would be a dark object to the background model.
  cv::remap(bgr, rectified, map1_, map2_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return rectified;
}

void FrameRectifier::MakeMapsFor(cv::Size size) {
  if (size == maps_size_) return;
  // The calibration's matrix scaled to this size, pixel centres kept at integers.
  const double sx = static_cast<double>(size.width) / calibration_.size.width;
  const double sy = static_cast<double>(size.height) / calibration_.size.height;
  const cv::Matx33d& k = calibration_.camera_matrix;
  const cv::Matx33d scaled(k(0, 0) * sx, 0, (k(0, 2) + 0.5) * sx - 0.5, 0, k(1, 1) * sy, (k(1, 2) + 0.5) * sy - 0.5,
                           0, 0, 1);
  cv::initUndistortRectifyMap(scaled, calibration_.distortion, cv::noArray(), k, calibration_.size, CV_16SC2, map1_,
                              map2_);
  maps_size_ = size;
}

}  // namespace simrip
