// SimRip — the 2-D Objecter on synthetic sequences of regions: ids follow moving objects, new
// regions start new objects, the hysteresis of deletion and confirmation, and colour keeping
// two nearby objects of the same size apart when they trade places.
#include <algorithm>
#include <stdexcept>

#include <gtest/gtest.h>

#include "sensing/objecter_2d.hpp"

namespace simrip::sensing {
namespace {

const cv::Vec3d kRed(130.0, 190.0, 170.0);
const cv::Vec3d kBlue(80.0, 150.0, 70.0);
const cv::Vec3d kYellow(220.0, 120.0, 200.0);

RegionFeatures At(double u, double v, int area, const cv::Vec3d& lab) {
  RegionFeatures f;
  f.region.area = area;
  f.region.centroid = {u, v};
  f.mean_lab = lab;
  return f;
}

TEST(Objecter2dTest, AMovingObjectKeepsItsIdAndIsConfirmedAfterMFrames) {
  Objecter objecter;
  const int m = objecter.config().confirm_after;
  int id = 0;
  for (int frame = 0; frame < 20; ++frame) {
    // 15 px a frame, with the area and lightness wobbling as segmentation does.
    const auto update = objecter.Update({At(100.0 + 15.0 * frame, 200.0 + 3.0 * frame, 2800 + 150 * (frame % 3),
                                            kRed + cv::Vec3d(8.0 * (frame % 2), 0.0, 0.0))});
    ASSERT_EQ(update.ids.size(), 1u);
    if (frame == 0) {
      id = update.ids[0];
      EXPECT_EQ(update.added, std::vector<int>{id});
    } else {
      EXPECT_EQ(update.ids[0], id) << "frame " << frame;
      EXPECT_TRUE(update.added.empty());
    }
    EXPECT_EQ(update.confirmed, frame == m - 1 ? std::vector<int>{id} : std::vector<int>{}) << "frame " << frame;
  }
  ASSERT_EQ(objecter.objects().size(), 1u);
  const VisualObject& o = objecter.objects()[0];
  EXPECT_TRUE(o.confirmed);
  EXPECT_EQ(o.frames_seen, 20);
  EXPECT_EQ(o.last_seen_frame, 19);
  EXPECT_DOUBLE_EQ(o.centroid.x, 100.0 + 15.0 * 19);
}

TEST(Objecter2dTest, ANewRegionGetsANewIdAndAFarJumpIsNotTheSameObject) {
  Objecter objecter;
  const int ball = objecter.Update({At(100, 100, 2800, kRed)}).ids[0];
  const auto second = objecter.Update({At(102, 101, 2800, kRed), At(400, 300, 2500, kYellow)});
  EXPECT_EQ(second.ids[0], ball);
  EXPECT_NE(second.ids[1], ball);
  EXPECT_EQ(second.added, std::vector<int>{second.ids[1]});
  // Same look, but 150 px away in one frame: 7.5 standard deviations, past the gate.
  const auto jump = objecter.Update({At(252, 101, 2800, kRed), At(400, 300, 2500, kYellow)});
  EXPECT_NE(jump.ids[0], ball);
  EXPECT_EQ(jump.ids[1], second.ids[1]);
  EXPECT_EQ(objecter.objects().size(), 3u) << "the ball is kept, unseen, beside the newcomer";
  EXPECT_EQ(objecter.Find(ball)->missed_in_a_row, 1);
  // A region a fifth the size, or of another colour, at the same place is someone else.
  EXPECT_GT(objecter.Cost(*objecter.Find(ball), At(102, 101, 560, kRed)), objecter.config().gate);
  EXPECT_GT(objecter.Cost(*objecter.Find(ball), At(102, 101, 2800, kBlue)), objecter.config().gate);
}

TEST(Objecter2dTest, AMissedFrameDoesNotDeleteButResetsConfirmation) {
  ObjecterConfig config;
  config.confirm_after = 4;
  Objecter objecter(config);
  const int id = objecter.Update({At(100, 100, 2000, kBlue)}).ids[0];
  for (int i = 0; i < 2; ++i) objecter.Update({At(100, 100, 2000, kBlue)});
  const auto missed = objecter.Update({});
  EXPECT_TRUE(missed.deleted.empty());
  ASSERT_NE(objecter.Find(id), nullptr);
  EXPECT_EQ(objecter.Find(id)->missed_in_a_row, 1);
  EXPECT_EQ(objecter.Find(id)->seen_in_a_row, 0);
  // Back: same id, but 3 + 1 frames with a gap are not 4 consistent ones.
  for (int i = 0; i < 3; ++i) {
    const auto back = objecter.Update({At(101, 100, 2000, kBlue)});
    EXPECT_EQ(back.ids[0], id);
    EXPECT_TRUE(back.confirmed.empty()) << "after the gap, frame " << i;
  }
  EXPECT_EQ(objecter.Update({At(101, 100, 2000, kBlue)}).confirmed, std::vector<int>{id});
  EXPECT_EQ(objecter.Find(id)->frames_seen, 7);
}

TEST(Objecter2dTest, NMissedFramesDeleteAndTheReturnIsANewObject) {
  Objecter objecter;
  const int n = objecter.config().max_missed;
  const int id = objecter.Update({At(300, 200, 2500, kYellow)}).ids[0];
  for (int i = 1; i < n; ++i) {
    EXPECT_TRUE(objecter.Update({}).deleted.empty()) << "missed " << i;
  }
  ASSERT_NE(objecter.Find(id), nullptr);
  EXPECT_EQ(objecter.Find(id)->missed_in_a_row, n - 1);
  EXPECT_EQ(objecter.Update({}).deleted, std::vector<int>{id});
  EXPECT_EQ(objecter.Find(id), nullptr);
  EXPECT_TRUE(objecter.objects().empty());
  const auto back = objecter.Update({At(300, 200, 2500, kYellow)});
  EXPECT_GT(back.ids[0], id) << "ids are never reused";
}

TEST(Objecter2dTest, TheSearchWidensWhileAnObjectIsUnseen) {
  Objecter objecter;
  const int id = objecter.Update({At(100, 100, 2800, kRed)}).ids[0];
  // 110 px is 5.5 standard deviations after one frame, past the gate; after 3 unseen frames
  // the spread has doubled and it is 2.75.
  EXPECT_GT(objecter.Cost(*objecter.Find(id), At(210, 100, 2800, kRed)), objecter.config().gate);
  for (int i = 0; i < 3; ++i) objecter.Update({});
  EXPECT_EQ(objecter.Update({At(210, 100, 2800, kRed)}).ids[0], id);
}

TEST(Objecter2dTest, TwoNearbyObjectsTradingPlacesKeepTheirIdsByColour) {
  const auto run = [](const ObjecterConfig& config) {
    Objecter objecter(config);
    const auto first = objecter.Update({At(300, 200, 2800, kRed), At(330, 200, 2800, kBlue)});
    // Swapped: red now on the right, blue on the left; listed in the same image order.
    const auto swapped = objecter.Update({At(300, 200, 2800, kBlue), At(330, 200, 2800, kRed)});
    EXPECT_TRUE(swapped.added.empty());
    return std::pair{first.ids, swapped.ids};
  };
  const auto [before, after] = run({});
  EXPECT_EQ(after[1], before[0]) << "red keeps its id";
  EXPECT_EQ(after[0], before[1]) << "blue keeps its id";
  // The control: with colour made meaningless, position alone trades the ids.
  ObjecterConfig colour_blind;
  colour_blind.colour_sd = {1e6, 1e6, 1e6};
  const auto [blind_before, blind_after] = run(colour_blind);
  EXPECT_EQ(blind_after, blind_before);
}

TEST(Objecter2dTest, RejectsBadConfigAndRegions) {
  const auto with = [](auto change) {
    ObjecterConfig config;
    change(config);
    return config;
  };
  EXPECT_THROW(Objecter(with([](ObjecterConfig& c) { c.position_sd_px = 0.0; })), std::invalid_argument);
  EXPECT_THROW(Objecter(with([](ObjecterConfig& c) { c.colour_sd[2] = -1.0; })), std::invalid_argument);
  EXPECT_THROW(Objecter(with([](ObjecterConfig& c) { c.gate = 0.0; })), std::invalid_argument);
  EXPECT_THROW(Objecter(with([](ObjecterConfig& c) { c.appearance_rate = 1.5; })), std::invalid_argument);
  EXPECT_THROW(Objecter(with([](ObjecterConfig& c) { c.max_missed = 0; })), std::invalid_argument);
  EXPECT_THROW(Objecter(with([](ObjecterConfig& c) { c.confirm_after = 0; })), std::invalid_argument);
  Objecter objecter;
  objecter.Update({At(100, 100, 2800, kRed)});
  EXPECT_THROW(objecter.Update({At(100, 100, 2800, kRed), At(200, 100, 0, kRed)}), std::invalid_argument);
  EXPECT_EQ(objecter.frames(), 1) << "a rejected frame changes nothing";
  EXPECT_EQ(objecter.objects().size(), 1u);
}

}  // namespace
}  // namespace simrip::sensing
