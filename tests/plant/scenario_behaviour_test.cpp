// SimRip — each scenario shows its defining behaviour in the plant's truth.
#include <cmath>

#include <gtest/gtest.h>

#include <set>

#include "tabletop/scenario_registry.hpp"
#include "tests/plant/camera_truth.hpp"

namespace simrip {
namespace {

using testing::InView;
using testing::SegmentHitsBox;

std::unique_ptr<TabletopScenario> Make(std::string_view name, std::uint64_t seed = 7) {
  auto scenario = MakeTabletopScenario(name, seed);
  if (!scenario) throw std::runtime_error("no scenario " + std::string(name));
  return scenario;
}

double DefaultSeconds(std::string_view name) {
  for (const ScenarioInfo& info : TabletopScenarios()) {
    if (info.name == name) return info.default_seconds;
  }
  return 0.0;
}

PlantObjectIndex Find(const Plant& plant, const std::string& name) {
  const PlantTruth truth(plant);
  for (PlantObjectIndex i = 0; i < truth.object_count(); ++i) {
    if (truth.object_spec(i).name == name) return i;
  }
  throw std::runtime_error("no object " + name);
}

TEST(ScenarioBehaviourTest, GlanceAndDragFacesTheUserFirstThenTheTableWhileTheRedBallIsDragged) {
  auto s = Make("glance_and_drag");
  const PlantTruth truth(s->plant());
  const PlantObjectIndex ball = Find(s->plant(), "red ball");
  const Eigen::Vector3d start = truth.object(ball).position;
  // At the start the camera's optical axis (the head's +x) points at the far side, where the
  // user sits: through the scene's look point, at their head's height over the middle seat.
  const Eigen::Vector3d gaze_start = truth.head_pose().linear().col(0);
  const Eigen::Vector3d to_user = (Eigen::Vector3d(0.75, 0.0, 0.3) - truth.head_pose().translation()).normalized();
  EXPECT_GT(gaze_start.dot(to_user), std::cos(0.01)) << gaze_start.transpose();
  s->RunUntil(DefaultSeconds("glance_and_drag"));
  const Eigen::Vector3d gaze_end = truth.head_pose().linear().col(0);
  EXPECT_LT(gaze_end.z(), -0.4) << "looks down at the table: " << gaze_end.transpose();
  const Eigen::Vector3d end = truth.object(ball).position;
  EXPECT_GT(end.x() - start.x(), 0.2) << "dragged toward the user's edge";
  EXPECT_NEAR(end.y(), start.y(), 0.03);
  EXPECT_FALSE(s->robot_busy());
}

TEST(ScenarioBehaviourTest, DragPullsTheBallTowardTheUsersEdgeUnderTheHand) {
  auto s = Make("drag");
  const PlantTruth truth(s->plant());
  const PlantObjectIndex ball = Find(s->plant(), "red ball");
  const Eigen::Vector3d start = truth.object(ball).position;
  double largest_step = 0.0;
  int hand_on_ball_steps = 0;
  Eigen::Vector3d last = start;
  while (s->seconds() < DefaultSeconds("drag")) {
    s->Step();
    const Eigen::Vector3d p = truth.object(ball).position;
    largest_step = std::max(largest_step, (p - last).norm());
    // The ball moves only while the palm is on it: its centre within the palm's footprint.
    const Eigen::Vector3d in_hand = truth.user_hand().inverse() * p;
    const bool under_palm = std::abs(in_hand.x()) < 0.045 && std::abs(in_hand.y()) < 0.04 && in_hand.z() < 0;
    if ((p - last).norm() > 1e-4) {
      EXPECT_TRUE(under_palm) << "ball moved without the hand at t=" << s->seconds();
    }
    hand_on_ball_steps += under_palm && (p - last).norm() > 1e-4;
    last = p;
  }
  const Eigen::Vector3d end = truth.object(ball).position;
  std::printf("drag: ball %.3f m toward the edge (x %.3f -> %.3f), largest step %.4f m, %d steps dragged\n",
              end.x() - start.x(), start.x(), end.x(), largest_step, hand_on_ball_steps);
  EXPECT_GT(end.x() - start.x(), 0.2);
  EXPECT_LT(end.x(), 0.45 - 0.03);  // still on the table
  EXPECT_NEAR(end.z(), 0.03, 2e-3);
  EXPECT_LT(largest_step, 0.003);   // 0.6 m/s at most: a continuous path
  EXPECT_GT(hand_on_ball_steps, 200);  // dragged for over a second
  EXPECT_GT(truth.user_hand().translation().x(), 0.45);  // the hand went back home
}

TEST(ScenarioBehaviourTest, RollOutSendsTheBallOutOfViewIntoTheBlock) {
  auto s = Make("roll_out");
  const PlantTruth truth(s->plant());
  const PlantObjectIndex ball = Find(s->plant(), "red ball"), block = Find(s->plant(), "blue block");
  // The robot sees the block first, then turns to the ball before the user's hand comes.
  EXPECT_TRUE(InView(s->plant(), truth.object(block).position));
  EXPECT_FALSE(InView(s->plant(), truth.object(ball).position));
  s->RunUntil(3.0);
  EXPECT_TRUE(InView(s->plant(), truth.object(ball).position));
  EXPECT_FALSE(InView(s->plant(), truth.object(block).position));
  const Eigen::Vector3d block_start = truth.object(block).position;
  s->RunUntil(DefaultSeconds("roll_out"));
  const Eigen::Vector3d b = truth.object(ball).position, k = truth.object(block).position;
  const double gap = (b - k).head<2>().norm() - 0.03 - 0.03;  // ball radius, block half-edge (face on)
  std::printf("roll_out: ball at (%.3f, %.3f), %.4f m from the block's face; block moved %.4f m\n", b.x(), b.y(), gap,
              (k - block_start).norm());
  EXPECT_LT(gap, 0.01);
  EXPECT_LT(truth.object(ball).velocity.norm(), 0.01);  // came to rest there
  EXPECT_FALSE(InView(s->plant(), b));
  EXPECT_FALSE(InView(s->plant(), k));
}

TEST(ScenarioBehaviourTest, LookAroundTakesObjectsOutOfViewAndBack) {
  auto s = Make("look_around");
  const PlantTruth truth(s->plant());
  std::vector<std::string> seen(truth.object_count());  // '1' in view, '0' out; runs collapsed
  while (s->seconds() < DefaultSeconds("look_around")) {
    s->Step();
    for (PlantObjectIndex i = 0; i < truth.object_count(); ++i) {
      const char now = InView(s->plant(), truth.object(i).position) ? '1' : '0';
      if (seen[i].empty() || seen[i].back() != now) seen[i] += now;
    }
  }
  for (PlantObjectIndex i = 0; i < truth.object_count(); ++i) {
    std::printf("look_around: %s %s\n", truth.object_spec(i).name.c_str(), seen[i].c_str());
  }
  EXPECT_NE(seen[Find(s->plant(), "red ball")].find("101"), std::string::npos);
  EXPECT_NE(seen[Find(s->plant(), "yellow block")].find("101"), std::string::npos);
  EXPECT_NE(seen[Find(s->plant(), "green block")].find("010"), std::string::npos);
  ASSERT_EQ(s->robot_log().size(), 8u);
  for (const RobotRecord& r : s->robot_log()) EXPECT_TRUE(r.outcome.ok()) << r.outcome.reason;
}

TEST(ScenarioBehaviourTest, OcclusionHandCoversTheBlockForAWhile) {
  auto s = Make("occlusion");
  const PlantTruth truth(s->plant());
  const PlantObjectIndex block = Find(s->plant(), "yellow block");
  const UserSpec& user = s->plant().config().user;
  std::string covered;  // runs of '1' covered, '0' not
  int covered_steps = 0;
  while (s->seconds() < DefaultSeconds("occlusion")) {
    s->Step();
    const bool now = SegmentHitsBox(testing::TrueCamera(s->plant()).translation(), truth.object(block).position,
                                    truth.user_hand(), user.palm_size);
    covered_steps += now;
    if (covered.empty() || covered.back() != "01"[now]) covered += "01"[now];
    EXPECT_TRUE(InView(s->plant(), truth.object(block).position));
  }
  std::printf("occlusion: covered %.2f s, runs %s\n", covered_steps * kControlPeriodSeconds, covered.c_str());
  EXPECT_EQ(covered, "010");
  EXPECT_GT(covered_steps * kControlPeriodSeconds, 1.0);
}

TEST(ScenarioBehaviourTest, WeighFindsTheHeavierBlock) {
  for (std::uint64_t seed : {1, 2}) {
    auto s = Make("weigh", seed);
    const PlantTruth truth(s->plant());
    s->RunUntil(DefaultSeconds("weigh"));
    std::vector<double> kg;
    for (const RobotRecord& r : s->robot_log()) {
      EXPECT_TRUE(r.outcome.ok()) << r.outcome.reason;
      if (r.procedure == "weigh") kg.push_back(r.outcome.value);
    }
    ASSERT_EQ(kg.size(), 2u);
    const double left = truth.object_spec(Find(s->plant(), "left block")).mass;
    const double right = truth.object_spec(Find(s->plant(), "right block")).mass;
    std::printf("weigh (seed %d): left %.2f kg read %.4f, right %.2f kg read %.4f\n", static_cast<int>(seed), left, kg[0],
                right, kg[1]);
    EXPECT_EQ(truth.object_spec(0).size, truth.object_spec(1).size);
    EXPECT_EQ(truth.object_spec(0).colour.rgb, truth.object_spec(1).colour.rgb);
    EXPECT_NE(left, right);
    EXPECT_EQ(left > right, kg[0] > kg[1]);
    EXPECT_FALSE(s->robot_busy());
  }
}

TEST(ScenarioBehaviourTest, CrowdLaysOutTwentyDistinctTokensApartOnTheTable) {
  auto s = Make("crowd");
  s->RunUntil(DefaultSeconds("crowd"));
  const PlantTruth truth(s->plant());
  ASSERT_EQ(truth.object_count(), 20);
  std::set<std::string> colours;
  std::set<double> sizes;
  std::set<PlantShape> shapes;
  std::set<std::tuple<std::string, double, PlantShape>> kinds;
  const Eigen::Vector3d table = s->plant().config().table_size;
  for (PlantObjectIndex i = 0; i < 20; ++i) {
    const PlantObjectSpec& spec = truth.object_spec(i);
    colours.insert(spec.colour.name);
    sizes.insert(spec.size.x());
    shapes.insert(spec.shape);
    kinds.insert({spec.colour.name, spec.size.x(), spec.shape});
    const Eigen::Vector3d p = truth.object(i).position;
    const double reach = spec.shape == PlantShape::kBall ? spec.size.x() / 2.0 : spec.size.head<2>().norm() / 2.0;
    EXPECT_LT(std::abs(p.x()) + reach, table.x() / 2.0) << spec.name;
    EXPECT_LT(std::abs(p.y()) + reach, table.y() / 2.0) << spec.name;
    EXPECT_NEAR(p.z(), spec.size.z() / 2.0, 2e-3) << spec.name;  // resting on the top
    for (PlantObjectIndex j = 0; j < i; ++j) {
      const PlantObjectSpec& other = truth.object_spec(j);
      const double other_reach =
          other.shape == PlantShape::kBall ? other.size.x() / 2.0 : other.size.head<2>().norm() / 2.0;
      EXPECT_GT((p - truth.object(j).position).head<2>().norm(), reach + other_reach) << spec.name << " / " << other.name;
    }
  }
  EXPECT_EQ(colours, (std::set<std::string>{"red", "green", "blue", "yellow", "purple"}));
  EXPECT_EQ(sizes.size(), 2u);
  EXPECT_EQ(shapes.size(), 2u);
  EXPECT_EQ(kinds.size(), 20u);
}

TEST(ScenarioBehaviourTest, UserMovesToTheNewSeatAndTheObjectsStayPut) {
  auto s = Make("user_moves");
  const PlantTruth truth(s->plant());
  std::vector<Eigen::Vector3d> before;
  for (PlantObjectIndex i = 0; i < truth.object_count(); ++i) before.push_back(truth.object(i).position);
  const Eigen::Vector3d head_start = truth.user_head();
  s->RunUntil(DefaultSeconds("user_moves"));
  std::printf("user_moves: head (%.3f, %.3f, %.3f) -> (%.3f, %.3f, %.3f)\n", head_start.x(), head_start.y(),
              head_start.z(), truth.user_head().x(), truth.user_head().y(), truth.user_head().z());
  EXPECT_LT((truth.user_head() - Eigen::Vector3d(0.75, -0.4, 0.35)).norm(), 1e-9);
  EXPECT_GT((truth.user_head() - head_start).norm(), 0.3);
  for (PlantObjectIndex i = 0; i < truth.object_count(); ++i) {
    EXPECT_LT((truth.object(i).position - before[i]).norm(), 1e-3) << truth.object_spec(i).name;
  }
  EXPECT_LT(std::abs(truth.user_hand().translation().y() - (0.2 - 0.4)), 2e-3);  // the hand came along
}

}  // namespace
}  // namespace simrip
