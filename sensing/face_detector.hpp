// SimRip — the user's head from OpenCV's stock Haar face cascade, on real camera images: the
// paper's face detector. The simulated user has no face (user_head.hpp finds it by skin colour);
// a real robot's frames do.
//
// Three steps, as user_head.hpp's, with the cascade in place of the skin regions:
//  1. Faces. The frame goes to grey and is histogram-equalised (the cascade was trained on
//     equalised faces, and equalising undoes the camera's exposure), then detectMultiScale
//     over a pyramid between the smallest and the largest face the camera can see a seated
//     user's make. The cascade answers square boxes: on a frontal face, from the brows to the
//     chin and a little wider than the cheeks. Equalising has a cost: it also stretches the
//     sensor noise of a large flat area (a bare table top) into full-range texture that passes
//     the cascade's early stages, ≈ 10× the time of the same frame unequalised (measured on one
//     core: 160 against 16–23 ms); without it, an under-exposed face is not found at all.
//  2. Projection. A frontal face looks at the camera, so the head's centre lies behind the
//     face along the ray through the box's centre: that ray from the camera pose X_WC meets
//     the same surface the skin detector uses (HeadSurface, RayOnSurface), which gives the
//     head's centre and its depth.
//  3. Size. The box's width times depth / fx is its width in metres at that depth; a face of
//     the wrong size for where the surface puts it (a face on a poster or a screen far behind
//     the user, a cascade false positive on the table) is no user's face. The largest face of
//     a plausible size wins, so an implausible one never hides the user.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "render/camera.hpp"
#include "sensing/user_head.hpp"

namespace simrip::sensing {

//! opencv-data's haarcascade_frontalface_default.xml, where CMake found it at build time.
std::string DefaultFaceCascade();

struct FaceDetectorConfig {
  //! The cascade file: the stock frontal-face cascade by default, the one the paper used.
  std::string cascade = DefaultFaceCascade();
  //! Ratio between the pyramid's scales: 1.1 (OpenCV's default) sizes a box to within ±5 %,
  //! well inside width_tolerance; 1.2 halves the time but misses more real faces.
  double scale_factor = 1.1;
  //! Overlapping detections a face needs: a true face collects a dozen at this scale step,
  //! the clutter of a real room's frame one to four; OpenCV's default 3 lets more through.
  int min_neighbours = 5;
  //! Smallest box searched, pixels: a 0.15 m face at 2.5 m at the head camera's focal length
  //! (586 px) is 35 px, and the cascade's own window is 24; the small scales cost the most.
  int min_size = 32;
  //! Largest box searched, pixels: the same face at 0.3 m, nearer than the arm lets a user sit.
  int max_size = 320;
  //! The cascade box's width on an adult's face, metres: about the head's breadth.
  double face_width = 0.15;
  //! A face is plausible if its width at the surface's depth is within this factor of
  //! face_width either way: adults' faces vary by ±10 %, the box by ±5–8 %, and a user leaning
  //! 0.3 m toward or away from the surface at 1.3 m changes the depth by ≈ 25 %.
  double width_tolerance = 1.5;
  HeadSurface surface;
};

//! The stock face detector, projected onto the head surface. Not copyable (the cascade keeps
//! scratch buffers for a frame); Find is safe from several threads but runs one at a time. A
//! moved-from detector may only be assigned to or destroyed.
class FaceDetector {
 public:
  //! Loads the cascade. Throws std::invalid_argument naming the file if it cannot be loaded,
  //! or naming the parameter if the config is out of range (scale_factor ≤ 1,
  //! min_neighbours < 0, min_size < 1 or > max_size, face_width ≤ 0, width_tolerance < 1).
  explicit FaceDetector(FaceDetectorConfig config = {});
  ~FaceDetector();
  FaceDetector(FaceDetector&&) noexcept;
  FaceDetector& operator=(FaceDetector&&) noexcept;

  const FaceDetectorConfig& config() const { return config_; }

  //! Every face the cascade finds in an 8-bit BGR frame taken from camera pose X_WC whose ray
  //! meets the surface, largest box first, before the size rule: for tests and tuning. Each
  //! has p_W, diameter (the box's width in metres at p_W's depth) and region (box, its area
  //! and centre; label 0 and circle_fill 0, as the cascade gives no outline). Throws
  //! std::invalid_argument unless the frame is CV_8UC3 of the intrinsics' size.
  std::vector<UserHead> Candidates(const cv::Mat& bgr, const render::Intrinsics& intrinsics,
                                   const Eigen::Isometry3d& X_WC) const;

  //! True if a candidate's diameter is within width_tolerance of face_width.
  bool Plausible(const UserHead& candidate) const;

  //! The user's head: the largest plausible candidate; none if there is none. Throws as
  //! Candidates does.
  std::optional<UserHead> Find(const cv::Mat& bgr, const render::Intrinsics& intrinsics,
                               const Eigen::Isometry3d& X_WC) const;

 private:
  struct Cascade;
  FaceDetectorConfig config_;
  std::unique_ptr<Cascade> cascade_;
};

}  // namespace simrip::sensing
