#include "perception/vision.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "perception/colour_names.hpp"
#include "sensing/lab.hpp"
#include "sensing/regions.hpp"
#include "sensing/table_projection.hpp"

namespace simrip {
namespace {

//! Skin within this many pixels of a region hides part of it (the box filter rounds the skin
//! mask's outline by about half its 5-pixel side).
constexpr int kSkinReach = 4;

//! Sets the region's pixels in `mask`.
void Paint(const cv::Mat& labels, const sensing::Region& region, cv::Mat& mask) {
  for (int row = region.box.y; row < region.box.y + region.box.height; ++row) {
    const int* label = labels.ptr<int>(row);
    std::uint8_t* out = mask.ptr<std::uint8_t>(row);
    for (int col = region.box.x; col < region.box.x + region.box.width; ++col) {
      if (label[col] == region.label) out[col] = 255;
    }
  }
}

//! True if any pixel of the region lies in `near_skin`.
bool TouchesMask(const cv::Mat& labels, const sensing::Region& region, const cv::Mat& near_skin) {
  for (int row = region.box.y; row < region.box.y + region.box.height; ++row) {
    const int* label = labels.ptr<int>(row);
    const std::uint8_t* skin = near_skin.ptr<std::uint8_t>(row);
    for (int col = region.box.x; col < region.box.x + region.box.width; ++col) {
      if (label[col] == region.label && skin[col] != 0) return true;
    }
  }
  return false;
}

//! Skin in shade this many pixels from lit skin is the hand's own: the palm's sides and
//! fingers turned from the light, about 1.5 cm at arm's length, not the shadow beyond them.
constexpr int kShadedSkinReach = 16;

//! The reach of a hand at `p_W` whose image box is `box`: to the farthest of its corners cast
//! on the hand's plane.
double ReachOnPlane(const Eigen::Vector3d& p_W, const cv::Rect& box, const render::Intrinsics& intrinsics,
                    const Eigen::Isometry3d& X_WC) {
  double reach = 0.0;
  for (const cv::Point corner : {box.tl(), cv::Point(box.br().x, box.y), box.br(), cv::Point(box.x, box.br().y)}) {
    if (const auto on_plane = sensing::PixelOnPlane(intrinsics, X_WC, corner.x, corner.y, kHandHeight)) {
      reach = std::max(reach, (on_plane->head<2>() - p_W.head<2>()).norm());
    }
  }
  return reach;
}

}  // namespace

Vision::Vision(const render::Intrinsics& intrinsics, const VisionConfig& config)
    : intrinsics_(intrinsics),
      config_(config),
      background_(config.background),
      exposure_(config.exposure),
      objecter_(config.objecter),
      colours_(config.colours) {
  if (config.face_every < 1) throw std::invalid_argument("the face detector must run on one frame in 1 or more");
  if (config.head_detector == HeadDetector::kFace) face_.emplace(config.face);
}

void Vision::FindUser(const cv::Mat& bgr, const Eigen::Isometry3d& X_WC, FramePercepts& percepts) {
  near_skin_.create(skin_.size(), CV_8UC1);
  near_skin_.setTo(0);
  any_skin_ = false;
  // Fewer skin pixels than the smallest region kept: no candidate, and no labelling to pay.
  const auto candidates_in = [&](const cv::Mat& mask, cv::Mat& labels) {
    return cv::countNonZero(mask) < config_.user_head.min_area
               ? std::vector<sensing::UserHead>{}
               : sensing::SkinCandidatesInMask(mask, intrinsics_, X_WC, config_.user_head, labels);
  };
  // A shadow on a wooden table has the colour of skin in shade, and the background takes both
  // for shadow. A head is told by its shape and place, lit or not: a user lit from behind shows
  // the robot a face in shade.
  std::optional<sensing::UserHead> head;
  for (const sensing::UserHead& candidate : candidates_in(skin_, skin_labels_)) {
    if (!sensing::LooksLikeHead(candidate, config_.user_head)) continue;
    Paint(skin_labels_, candidate.region, near_skin_);
    any_skin_ = true;
    if (!head || candidate.region.area > head->region.area) head = candidate;
  }
  if (face_) {
    if ((counts_.frames - 1) % config_.face_every == 0) {
      last_face_ = face_->Find(bgr, intrinsics_, X_WC);
      ++counts_.face_runs;
    }
    head = last_face_;
  }
  // A hand is the lit skin, which the background does not explain, and the skin in shade at
  // its edge: the sides of the palm, not the shadow it casts on the table.
  cv::bitwise_and(skin_, foreground_, hand_skin_);
  // The majority of each 5x5 block: skin in shade whose colour the camera's noise carries
  // across the shadow's bound one frame and back the next would make the hand's outline flicker.
  cv::medianBlur(hand_skin_, hand_skin_, 5);
  cv::dilate(hand_skin_, hand_skin_,
             cv::getStructuringElement(cv::MORPH_RECT, {2 * kShadedSkinReach + 1, 2 * kShadedSkinReach + 1}));
  hand_skin_ &= skin_;
  const sensing::UserHead* hand = nullptr;
  const std::vector<sensing::UserHead> hands = candidates_in(hand_skin_, hand_labels_);
  for (const sensing::UserHead& candidate : hands) {
    Paint(hand_labels_, candidate.region, near_skin_);
    any_skin_ = true;
    if (head && candidate.region.box.contains(cv::Point(head->region.centroid))) continue;
    if (!hand || candidate.region.area > hand->region.area) hand = &candidate;
  }
  if (head) {
    percepts.user_head_W = head->p_W;
    ++counts_.heads;
  }
  if (hand) {
    const auto& c = hand->region.centroid;
    if (const auto p_W = sensing::PixelOnPlane(intrinsics_, X_WC, c.x, c.y, kHandHeight)) {
      percepts.hand = HandPercept{*p_W, hand->region.box, ReachOnPlane(*p_W, hand->region.box, intrinsics_, X_WC)};
    }
  }
}

bool Vision::NewView(const Eigen::Isometry3d& X_WC) const {
  if (!learned_from_) return true;
  const Eigen::Vector3d axis_then = learned_from_->linear().col(2), axis_now = X_WC.linear().col(2);
  return std::acos(std::clamp(axis_then.dot(axis_now), -1.0, 1.0)) > config_.relearn_turn ||
         (X_WC.translation() - learned_from_->translation()).norm() > config_.relearn_shift;
}

FramePercepts Vision::See(const cv::Mat& bgr, const Eigen::Isometry3d& X_WC) {
  if (bgr.type() != CV_8UC3 || bgr.cols != intrinsics_.width || bgr.rows != intrinsics_.height) {
    throw std::invalid_argument("a frame must be " + std::to_string(intrinsics_.width) + "x" +
                                std::to_string(intrinsics_.height) + " 8-bit BGR; got " + std::to_string(bgr.cols) +
                                "x" + std::to_string(bgr.rows) + " of type " + std::to_string(bgr.type()));
  }
  lab_ = sensing::ToLab(exposure_.Correct(bgr, background_));
  ++counts_.frames;
  FramePercepts percepts;
  percepts.background_learned = NewView(X_WC);
  if (percepts.background_learned) {
    background_.Learn(lab_);
    learned_from_ = X_WC;
  }
  percepts.camera = {intrinsics_, X_WC};
  background_.Segment(lab_, foreground_);
  skin_ = sensing::SkinMask(lab_, config_.user_head);
  FindUser(bgr, X_WC, percepts);
  // The user's hand and face are foreground too, but not objects on the table. Only skin
  // regions big enough for a hand count: the blend of a red token's rim with the table looks
  // like skin along a pixel or two.
  if (any_skin_) {
    foreground_.setTo(0, near_skin_);
    cv::dilate(near_skin_, near_skin_, cv::getStructuringElement(cv::MORPH_RECT, {2 * kSkinReach + 1, 2 * kSkinReach + 1}));
  }
  // Tokens touching in the image (one on another) are one region until cut by colour.
  const auto found = sensing::SplitByColour(lab_, labels_, sensing::FindRegions(foreground_, config_.min_region_area, labels_),
                                            config_.min_region_area, config_.colour_split);
  const auto regions = sensing::DescribeRegions(lab_, labels_, found, config_.shape);
  counts_.regions += static_cast<std::int64_t>(regions.size());
  const sensing::ObjecterUpdate update = objecter_.Update(regions);

  for (std::size_t i = 0; i < regions.size(); ++i) {
    const sensing::RegionFeatures& region = regions[i];
    const auto on_table = sensing::ProjectToTable(region, intrinsics_, X_WC);
    if (!on_table) continue;
    const Eigen::Vector3d lab(region.mean_lab[0], region.mean_lab[1], region.mean_lab[2]);
    const bool partly_hidden = TouchesImageBorder(region.region.box, intrinsics_) ||
                               (any_skin_ && TouchesMask(labels_, region.region, near_skin_));
    // Whole regions teach the colour models; the name comes from the model's mean over every
    // region of that colour, so it does not flicker with one frame's shading.
    const int colour = partly_hidden ? colours_.Classify(region.mean_lab) : colours_.Learn(region.mean_lab);
    const cv::Vec3d named = colour >= 0 ? colours_.models()[colour].mean : region.mean_lab;
    ObjectPercept& percept = percepts.objects.emplace_back();
    percept.p_W = on_table->p_WO;
    percept.size = on_table->size;
    percept.shape = region.shape == sensing::Shape::kRound ? Shape::kBall : Shape::kBlock;
    percept.color = NameColour({named[0], named[1], named[2]});
    percept.lab = lab;
    percept.partly_hidden = partly_hidden;
    percept.cut_from = region.region.cut_from;
    percept.visual_id = update.ids[i];
    percept.confirmed = objecter_.Find(update.ids[i])->confirmed;
  }
  return percepts;
}

}  // namespace simrip
