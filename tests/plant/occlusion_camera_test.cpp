// SimRip — the head camera's images of the occlusion scenario: the user's hand really hides
// the block in the pixels, not only in geometry.
#include <gtest/gtest.h>

#include "plant/head_camera.hpp"
#include "tabletop/scenario_registry.hpp"
#include "tests/plant/camera_truth.hpp"

namespace simrip {
namespace {

//! The pixel of the image at which the block's centre projects (noise-free camera).
cv::Vec3b PixelAtBlock(HeadCamera& camera, const Plant& plant, PlantObjectIndex block) {
  const CameraFrame frame = camera.Capture(plant, 0);
  const render::Camera pinhole{camera.intrinsics(), testing::TrueCamera(plant)};
  const auto uv = render::Project(pinhole, PlantTruth(plant).object(block).position);
  EXPECT_TRUE(uv.has_value());
  return frame.image.at<cv::Vec3b>(static_cast<int>(std::lround(uv->y())), static_cast<int>(std::lround(uv->x())));
}

TEST(OcclusionCameraTest, TheHandHidesTheBlockInTheImage) {
  auto scenario = MakeTabletopScenario("occlusion", 7);
  ASSERT_NE(scenario, nullptr);
  const Plant& plant = scenario->plant();
  const PlantTruth truth(plant);
  PlantObjectIndex block = -1;
  for (PlantObjectIndex i = 0; i < truth.object_count(); ++i) {
    if (truth.object_spec(i).name == "yellow block") block = i;
  }
  ASSERT_GE(block, 0);
  HeadCameraConfig config;
  config.noise_sigma = 0.0;
  HeadCamera camera(config, plant.config().arm, 1);
  // BGR: the yellow block has almost no blue; the hand's skin has plenty.
  scenario->Step();
  EXPECT_LT(PixelAtBlock(camera, plant, block)[0], 80) << "the block should be visible at the start";
  const UserSpec& user = plant.config().user;
  bool covered = false;
  while (!covered && scenario->seconds() < 10.0) {
    scenario->Step();
    covered = testing::SegmentHitsBox(testing::TrueCamera(plant).translation(), truth.object(block).position,
                                      truth.user_hand(), user.palm_size);
  }
  ASSERT_TRUE(covered);
  EXPECT_GT(PixelAtBlock(camera, plant, block)[0], 100) << "the hand should hide the block";
}

}  // namespace
}  // namespace simrip
