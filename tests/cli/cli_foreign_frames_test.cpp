// SimRip tests — frames from another renderer through `simrip ingest`: tabletops that POV-Ray
// drew (scripts/foreign_frames) under a warm and a cool light, with a point light's hard shadows
// or an area light's soft ones, gamma-correct shading, anti-aliased edges and specular
// highlights. The model must find every token in view where it is, with its size, colour and
// shape, and nothing else. The truth beside each frame is read here only.
#include <algorithm>
#include <array>
#include <cmath>

#include "tests/cli/cli_support.hpp"

namespace simrip {
namespace {

using namespace cli_testing;  // NOLINT: the shared helpers of these tests

const std::filesystem::path kSets = SIMRIP_FOREIGN_FRAMES_DIR;

struct TrueToken {
  std::string shape, colour;
  Eigen::Vector3d size, position;
  bool in_view = false;
};

std::vector<TrueToken> ReadTruth(const std::filesystem::path& file) {
  const json truth = json::parse(FileBytes(file));
  std::vector<TrueToken> tokens;
  for (const json& object : truth.at("objects")) {
    const auto vec = [&](const char* key) {
      const json& v = object.at(key);
      return Eigen::Vector3d(v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>());
    };
    tokens.push_back({object.at("shape"), object.at("colour"), vec("size"), vec("position"), object.at("in_view")});
  }
  return tokens;
}

Eigen::Vector3d LongestFirst(double a, double b, double c) {
  std::array<double, 3> edges{a, b, c};
  std::sort(edges.rbegin(), edges.rend());
  return {edges[0], edges[1], edges[2]};
}

//! A ball's diameter three times, or a block's edges, longest first.
Eigen::Vector3d Extent(const ObjectProperties& properties) {
  if (properties.shape == Shape::kBall) return Eigen::Vector3d::Constant(2.0 * properties.radius);
  return LongestFirst(properties.size[0], properties.size[1], properties.size[2]);
}

Eigen::Vector3d Extent(const TrueToken& token) {
  if (token.shape == "ball") return Eigen::Vector3d::Constant(token.size.x());
  return LongestFirst(token.size.x(), token.size.y(), token.size.z());
}

Eigen::Vector3d At(const ObjectView& object) { return {object.position[0], object.position[1], object.position[2]}; }

double Quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size() - 1)))];
}

class ForeignFramesTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ForeignFramesTest, EveryTokenInViewIsFoundWhereItIsWithItsSizeColourAndShapeAndNothingElse) {
  const std::filesystem::path set = kSets / GetParam();
  TempEpisodePath db("foreign-" + GetParam());
  const ChildExit done = testing::Run(
      Simrip({"ingest", "--manifest", (set / "manifest.jsonl").string(), "--out", db.path()}), milliseconds(60000));
  ASSERT_FALSE(done.timed_out);
  ASSERT_EQ(done.code, 0) << done.err;
  EXPECT_NE(done.out.find("20 frames ingested, 0 rejected"), std::string::npos) << done.out;
  auto queries = EpisodeQueries::Open(db.path());
  ASSERT_TRUE(queries) << queries.error().message;
  const auto world = (*queries)->WorldAt(TimeSpec::Latest());
  ASSERT_TRUE(world) << world.error().message;
  std::vector<const ObjectView*> believed;
  for (const ObjectView& object : world->objects) {
    if (object.status != ObjectStatus::kGone) believed.push_back(&object);
  }
  const std::vector<TrueToken> truth = ReadTruth(set / "truth.json");

  // Each true token in view against the believed object nearest to it.
  std::vector<double> position_errors, size_errors;
  for (const TrueToken& token : truth) {
    if (!token.in_view) continue;
    const ObjectView* nearest = nullptr;
    double distance = INFINITY;
    for (const ObjectView* object : believed) {
      const double d = (At(*object) - token.position).norm();
      if (d < distance) {
        distance = d;
        nearest = object;
      }
    }
    ASSERT_NE(nearest, nullptr) << "nothing believed";
    SCOPED_TRACE(token.colour + " " + token.shape + " at " + std::to_string(token.position.x()) + ", " +
                 std::to_string(token.position.y()));
    EXPECT_LT(distance, 0.01) << "not found where it is";
    position_errors.push_back(distance);
    EXPECT_EQ(nearest->properties.color.name, token.colour);
    EXPECT_EQ(ShapeName(nearest->properties.shape), token.shape);
    const Eigen::Vector3d ratio = Extent(nearest->properties).cwiseQuotient(Extent(token));
    size_errors.push_back((ratio - Eigen::Vector3d::Ones()).cwiseAbs().maxCoeff());
    EXPECT_LE(size_errors.back(), 0.10) << "believed " << Extent(nearest->properties).transpose();
  }
  ASSERT_GE(position_errors.size(), 6u) << "each set shows six tokens or more";
  std::printf("%s: %zu tokens in view, %zu believed; position median %.1f mm, p95 %.1f mm; size p95 %.0f%%\n",
              GetParam().c_str(), position_errors.size(), believed.size(), 1e3 * Quantile(position_errors, 0.5),
              1e3 * Quantile(position_errors, 0.95), 100 * Quantile(size_errors, 0.95));
  EXPECT_LE(Quantile(position_errors, 0.5), 0.003);
  EXPECT_LE(Quantile(position_errors, 0.95), 0.01);
  // No phantom: every believed object stands on a true token, in view or not.
  for (const ObjectView* object : believed) {
    double distance = INFINITY;
    for (const TrueToken& token : truth) distance = std::min(distance, (At(*object) - token.position).norm());
    EXPECT_LT(distance, 0.03) << "a " << object->properties.color.name << " " << ShapeName(object->properties.shape)
                              << " at " << object->position[0] << ", " << object->position[1] << " is nothing";
  }
}

INSTANTIATE_TEST_SUITE_P(PovRay, ForeignFramesTest,
                         ::testing::Values("crowd_warm", "crowd_cool", "soak3_warm_soft", "soak4_cool"));

}  // namespace
}  // namespace simrip
