// SimRip — the sensing chain on the crowd scenario's head-camera frame, checked against plant
// truth: every token fully in view is found, projected onto the table near its true centre,
// its colour told apart from the other four and its shape named.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include "plant/scenarios/layout.hpp"
#include "tabletop/scenario_registry.hpp"
#include "robot/kinematics.hpp"
#include "sensing/colour_models.hpp"
#include "sensing/table_projection.hpp"
#include "tests/plant/camera_truth.hpp"
#include "tests/sensing/tabletop_frames.hpp"

namespace simrip {
namespace {

//! Whether every corner of the object's bounding cube lands inside the image, 2 px in.
bool FullyInView(const render::Camera& camera, const ObjectTruth& truth, const PlantObjectSpec& spec) {
  const double h = spec.size.maxCoeff() / 2.0;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d offset((corner & 1) ? h : -h, (corner & 2) ? h : -h, (corner & 4) ? h : -h);
    const auto uv = render::Project(camera, truth.position + offset);
    if (!uv || uv->x() < 2 || uv->y() < 2 || uv->x() > camera.intrinsics.width - 3 ||
        uv->y() > camera.intrinsics.height - 3) {
      return false;
    }
  }
  return true;
}

struct Match {
  PlantObjectIndex token;
  sensing::RegionFeatures region;
};

class CrowdPerceptionTest : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(CrowdPerceptionTest, FindsProjectsAndTellsApartEveryTokenInView) {
  auto scenario = MakeTabletopScenario("crowd", GetParam());
  ASSERT_NE(scenario, nullptr);
  const Plant& plant = scenario->plant();
  const PlantTruth truth(plant);
  // Learned from the crowd's first frame, the tokens in it (still settling onto the table).
  const sensing::BackgroundColours background = testing::FirstFrameBackground(plant);
  scenario->RunUntil(3.0);  // settled: the tokens were dropped in place at the start
  HeadCamera camera({}, plant.config().arm, GetParam());
  const cv::Mat lab = sensing::ToLab(camera.Capture(plant, scenario->step_count()).image);
  cv::Mat foreground, labels;
  background.Segment(lab, foreground);
  const auto regions = sensing::DescribeRegions(lab, labels, sensing::FindRegions(foreground, 50, labels));

  // The pose the real pipeline would get from sensed angles; here the plant's true ones.
  const Eigen::Isometry3d X_WC = ForwardKinematics(plant.config().arm, truth.joint_angles()).X_WC;
  const render::Camera pinhole{camera.intrinsics(), X_WC};
  std::vector<Match> matches;
  for (PlantObjectIndex i = 0; i < truth.object_count(); ++i) {
    if (!FullyInView(pinhole, truth.object(i), truth.object_spec(i))) continue;
    const Eigen::Vector2d uv = *render::Project(pinhole, truth.object(i).position);
    const auto hit = std::find_if(regions.begin(), regions.end(), [&](const sensing::RegionFeatures& r) {
      return r.region.box.contains(cv::Point(static_cast<int>(uv.x()), static_cast<int>(uv.y())));
    });
    ASSERT_NE(hit, regions.end()) << truth.object_spec(i).name << " is in view but no region covers it";
    matches.push_back({i, *hit});
  }
  ASSERT_GE(matches.size(), 8u) << "the watch pose should see most of the crowd";
  // Tokens cut by the image border make regions too; every other region must be a token.
  const cv::Rect inner(1, 1, camera.intrinsics().width - 2, camera.intrinsics().height - 2);
  const auto whole = std::count_if(regions.begin(), regions.end(), [&](const sensing::RegionFeatures& r) {
    return (r.region.box & inner) == r.region.box;
  });
  EXPECT_EQ(static_cast<std::size_t>(whole), matches.size()) << "every region inside the image should be a token";

  // 1 px is about 1 mm at the camera's 0.6 m; size and centroid errors of a few pixels stay
  // well inside 1 cm, the accuracy the world asks of sensing in the median.
  constexpr double kBound = 0.01;
  double worst = 0.0;
  int shapes_right = 0;
  sensing::ColourModels colours;
  std::map<std::string, int> model_of_colour;
  std::map<int, std::string> colour_of_model;
  for (const Match& m : matches) {
    const PlantObjectSpec& spec = truth.object_spec(m.token);
    const auto object = sensing::ProjectToTable(m.region, camera.intrinsics(), X_WC);
    ASSERT_TRUE(object.has_value()) << spec.name;
    const double error = (object->p_WO - truth.object(m.token).position).norm();
    worst = std::max(worst, error);
    EXPECT_LT(error, kBound) << spec.name;
    EXPECT_NEAR(object->size, spec.size.x(), 0.2 * spec.size.x()) << spec.name;
    shapes_right += (m.region.shape == sensing::Shape::kRound) == (spec.shape == PlantShape::kBall);
    const int model = colours.Learn(m.region.mean_lab);
    const auto [it, fresh] = model_of_colour.emplace(spec.colour.name, model);
    EXPECT_EQ(it->second, model) << spec.name << " fell in another colour's model";
    const auto [jt, fresh_model] = colour_of_model.emplace(model, spec.colour.name);
    EXPECT_EQ(jt->second, spec.colour.name) << spec.name << " shares a model with " << jt->second;
  }
  EXPECT_GE(shapes_right, static_cast<int>(std::ceil(0.9 * matches.size())));
  EXPECT_EQ(colours.models().size(), model_of_colour.size());
  std::printf("crowd seed %llu: %zu tokens in view, worst error %.1f mm, shapes right %d\n",
              static_cast<unsigned long long>(GetParam()), matches.size(), worst * 1000.0, shapes_right);
  RecordProperty("tokens_in_view", static_cast<int>(matches.size()));
  RecordProperty("worst_error_mm", static_cast<int>(std::lround(worst * 1000.0)));
  RecordProperty("shapes_right", shapes_right);
}

INSTANTIATE_TEST_SUITE_P(Seeds, CrowdPerceptionTest, ::testing::Values(7u, 11u, 23u));

}  // namespace
}  // namespace simrip
