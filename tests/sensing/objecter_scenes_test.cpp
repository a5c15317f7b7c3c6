// SimRip — the 2-D Objecter on the plant's head-camera frames, 10 Hz, the background colours
// learned from the scene's own first frame, its object in it. In `drag` the user's palm lies on
// the ball and hides it wholly for most of the drag while pulling it some 300 px across the
// image; in `occlusion` the hand hovers between the camera and the block. Which ids survive is
// asserted, and why, below.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tabletop/scenario_registry.hpp"
#include "sensing/objecter_2d.hpp"
#include "tests/plant/camera_truth.hpp"
#include "tests/sensing/tabletop_frames.hpp"

namespace simrip {
namespace {

//! One camera frame's regions, where the scenario's first object projects, and the frame index.
struct SceneFrame {
  int index = 0;
  std::vector<sensing::RegionFeatures> regions;
  Eigen::Vector2d object_uv;
};

//! Plays `name` for `seconds`, handing every camera frame's regions to `see`.
void PlayFrames(const std::string& name, std::uint64_t seed, double seconds,
                const std::function<void(const SceneFrame&)>& see) {
  auto scenario = MakeTabletopScenario(name, seed);
  ASSERT_NE(scenario, nullptr);
  const Plant& plant = scenario->plant();
  const PlantTruth truth(plant);
  const sensing::BackgroundColours background = testing::FirstFrameBackground(plant);
  HeadCamera camera({}, plant.config().arm, seed);
  cv::Mat foreground, labels;
  SceneFrame frame;
  for (; scenario->seconds() < seconds; scenario->Step()) {
    if (!camera.Due(scenario->step_count())) continue;
    const cv::Mat lab = sensing::ToLab(camera.Capture(plant, scenario->step_count()).image);
    background.Segment(lab, foreground);
    frame.regions = sensing::DescribeRegions(lab, labels, sensing::FindRegions(foreground, 50, labels));
    const render::Camera pinhole{camera.intrinsics(), testing::TrueCamera(plant)};
    frame.object_uv = *render::Project(pinhole, truth.object(0).position);
    see(frame);
    ++frame.index;
  }
}

//! How the object looked alone in the first frame.
struct Alone {
  double area = 0.0;
  cv::Vec3d lab;
};

//! Whether the region's bounding box holds the image point.
bool Covers(const sensing::Region& r, const Eigen::Vector2d& uv) {
  return r.box.contains(cv::Point(static_cast<int>(uv.x()), static_cast<int>(uv.y())));
}

//! Whether a region over the object shows it on its own: no bigger than it was alone, and of
//! its chroma (a hand merged with it is several times bigger, or pulls a and b toward skin).
bool ShowsItAlone(const sensing::RegionFeatures& f, const Alone& alone) {
  return f.region.area < 1.5 * alone.area && std::abs(f.mean_lab[1] - alone.lab[1]) < 8.0 &&
         std::abs(f.mean_lab[2] - alone.lab[2]) < 8.0;
}

//! What happened to the scenario's first object's id over the frames.
struct IdHistory {
  int id = 0;                 //!< the object's id when first seen alone
  int other_ids = 0;          //!< frames a region showing it alone carried another id
  int frames_alone = 0;       //!< frames a region showed it alone
  int longest_unseen = 0;     //!< longest run of frames without such a region
  bool deleted = false;       //!< its id was deleted
  bool confirmed = false;     //!< its id was confirmed
  int hand_took_its_id = 0;   //!< frames a region over it 1.5 times its size (the hand) carried its id
  double last_error_px = 0.0; //!< the database's centroid against the truth, last frame
  double travel_px = 0.0;     //!< the object's true image displacement, first frame to last
};

//! Feeds the frames to `objecter` and follows the object's id.
std::function<void(const SceneFrame&)> Follow(sensing::Objecter& objecter, IdHistory& h) {
  return [&objecter, &h, alone = Alone{}, start = Eigen::Vector2d::Zero().eval(), unseen = 0](const SceneFrame& frame) mutable {
    const auto update = objecter.Update(frame.regions);
    if (frame.index == 0) {
      ASSERT_EQ(frame.regions.size(), 1u) << "the object alone is in view at the start";
      alone = {static_cast<double>(frame.regions[0].region.area), frame.regions[0].mean_lab};
      h.id = update.ids[0];
      start = frame.object_uv;
    }
    h.travel_px = (frame.object_uv - start).norm();
    bool seen = false;
    for (std::size_t j = 0; j < frame.regions.size(); ++j) {
      if (!Covers(frame.regions[j].region, frame.object_uv)) continue;
      if (ShowsItAlone(frame.regions[j], alone)) {
        seen = true;
        h.other_ids += update.ids[j] != h.id;
      } else if (frame.regions[j].region.area >= 1.5 * alone.area) {
        h.hand_took_its_id += update.ids[j] == h.id;
      }  // else a mix, the object emerging with a finger still on it: either id is fair
    }
    h.frames_alone += seen;
    unseen = seen ? 0 : unseen + 1;
    h.longest_unseen = std::max(h.longest_unseen, unseen);
    h.deleted |= std::ranges::find(update.deleted, h.id) != update.deleted.end();
    h.confirmed |= std::ranges::find(update.confirmed, h.id) != update.confirmed.end();
    if (const auto* o = objecter.Find(h.id)) {
      h.last_error_px = std::hypot(o->centroid.x - frame.object_uv.x(), o->centroid.y - frame.object_uv.y());
    }
  };
}

class ObjecterDragTest : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(ObjecterDragTest, TheDraggedBallKeepsOneIdThroughItsCoverUnderThePalm) {
  sensing::Objecter objecter;
  IdHistory h;
  PlayFrames("drag", GetParam(), 8.0, Follow(objecter, h));
  std::printf("drag seed %llu: ball id %d, seen alone in %d frames, hidden for %d frames in a row, other ids %d, "
              "moved %.0f px, end error %.1f px\n",
              static_cast<unsigned long long>(GetParam()), h.id, h.frames_alone, h.longest_unseen, h.other_ids,
              h.travel_px, h.last_error_px);
  ASSERT_NE(h.id, 0);
  EXPECT_TRUE(h.confirmed);
  // The palm hides the ball for longer than a brief occlusion: most of the drag.
  EXPECT_GE(h.longest_unseen, 30);
  EXPECT_GT(h.travel_px, 200.0) << "and moves it far: the widening search is what finds it again";
  EXPECT_LT(h.longest_unseen, objecter.config().max_missed) << "N must outlast the cover for the id to survive";
  EXPECT_FALSE(h.deleted);
  EXPECT_EQ(h.other_ids, 0) << "the ball re-emerged from under the palm as someone else";
  EXPECT_EQ(h.hand_took_its_id, 0) << "the hand over the ball must not inherit the ball's id";
  ASSERT_NE(objecter.Find(h.id), nullptr);
  EXPECT_LT(h.last_error_px, 3.0) << "the database follows the ball to where the drag left it";
}

INSTANTIATE_TEST_SUITE_P(Seeds, ObjecterDragTest, ::testing::Values(1u, 2u, 3u));

class ObjecterOcclusionTest : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(ObjecterOcclusionTest, TheBlockOutlastsTheHandUnlessNIsShorterThanTheCover) {
  sensing::Objecter patient;
  sensing::ObjecterConfig brief_config;
  brief_config.max_missed = 10;  // 1 s: shorter than the hand's hover
  sensing::Objecter brief(brief_config);
  IdHistory h, b;
  const auto follow = Follow(patient, h), follow_brief = Follow(brief, b);
  PlayFrames("occlusion", GetParam(), 6.0, [&](const SceneFrame& frame) {
    follow(frame);
    follow_brief(frame);
  });
  std::printf("occlusion seed %llu: block hidden for %d frames in a row; N = %d keeps id %d, N = %d gives %d frames "
              "of another id\n",
              static_cast<unsigned long long>(GetParam()), h.longest_unseen, patient.config().max_missed, h.id,
              brief_config.max_missed, b.other_ids);
  ASSERT_NE(h.id, 0);
  EXPECT_GT(h.longest_unseen, brief_config.max_missed);
  EXPECT_LT(h.longest_unseen, patient.config().max_missed);
  EXPECT_FALSE(h.deleted);
  EXPECT_EQ(h.other_ids, 0);
  EXPECT_EQ(h.hand_took_its_id, 0);
  // With N under the cover, the block is dropped while hidden and comes back as a new object,
  // unconfirmed again until it has been seen M frames in a row.
  EXPECT_TRUE(b.deleted);
  EXPECT_GT(b.other_ids, 0);
  ASSERT_EQ(brief.objects().size(), 1u) << "the block alone is left once the hand has gone";
  EXPECT_NE(brief.objects()[0].id, b.id);
  EXPECT_TRUE(brief.objects()[0].confirmed);
  EXPECT_EQ(brief.objects()[0].frames_seen, b.other_ids);
}

INSTANTIATE_TEST_SUITE_P(Seeds, ObjecterOcclusionTest, ::testing::Values(1u, 2u, 3u));

}  // namespace
}  // namespace simrip
