// SimRip — perception under a light that casts shadows, against the plant's truth, on the
// built-in tabletop scenarios: where the objects in view stand, their sizes, colours and
// shapes, and no object made of a shadow. Truth is read here only.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/perception/coupled_run.hpp"

namespace simrip {
namespace {

double Quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(q * static_cast<double>(values.size() - 1))];
}

struct Accuracy {
  std::vector<double> position;     //!< m, every visible object at every sample
  std::vector<double> size_error;   //!< |believed / true - 1|
  int wrong_colour = 0, wrong_shape = 0, phantoms = 0, sightings = 0;
  std::map<std::string, int> phantoms_in;  //!< by scenario
};

//! Believed objects in view against the nearest true one, over one run.
void Measure(const std::string& scenario, const testing::CoupledRun& run, Accuracy& out) {
  constexpr double kPhantom = 0.03;  // m: no true object this near
  for (const auto& sample : run.samples) {
    for (const ObjectState& object : sample.belief.objects) {
      if (object.status != ObjectStatus::kVisible) continue;
      const auto [nearest, distance] = testing::NearestTruth(sample, object);
      ++out.sightings;
      if (nearest < 0 || distance > kPhantom) {
        ++out.phantoms;
        ++out.phantoms_in[scenario];
        continue;
      }
      const PlantObjectSpec& spec = run.specs[static_cast<std::size_t>(nearest)];
      out.position.push_back(distance);
      const bool ball = object.properties.shape == Shape::kBall;
      const double believed = ball ? 2.0 * object.properties.radius : object.properties.size[0];
      out.size_error.push_back(std::abs(believed / spec.size.x() - 1.0));
      if (object.properties.color.name != spec.colour.name) ++out.wrong_colour;
      if (ball != (spec.shape == PlantShape::kBall)) ++out.wrong_shape;
    }
  }
}

Accuracy UnderTheLight(const render::Light& light, const PerceptionConfig& config) {
  Accuracy accuracy;
  for (const std::string name : {"crowd", "occlusion", "look_around", "weigh", "drag", "roll_out"}) {
    Scene scene = BuiltInScene(name, 2).value();
    scene.light = light;
    Measure(name, testing::RunCoupledScene(scene, 2, 10.0, 10, config), accuracy);
  }
  return accuracy;
}

void Print(const char* what, const Accuracy& a) {
  std::printf("%s: %d sightings; position median %.1f mm, p95 %.1f mm; size p95 %.0f%%; wrong colour %d, "
              "wrong shape %d, phantom %d\n",
              what, a.sightings, 1e3 * Quantile(a.position, 0.5), 1e3 * Quantile(a.position, 0.95),
              100.0 * Quantile(a.size_error, 0.95), a.wrong_colour, a.wrong_shape, a.phantoms);
}

void ExpectTheTargets(const Accuracy& a) {
  ASSERT_GT(a.sightings, 1000);
  EXPECT_LE(Quantile(a.position, 0.5), 0.003);
  EXPECT_LE(Quantile(a.position, 0.95), 0.01);
  EXPECT_LE(Quantile(a.size_error, 0.95), 0.10);
  EXPECT_EQ(a.wrong_colour, 0);
  EXPECT_EQ(a.wrong_shape, 0);
  // No object of a shadow. occlusion is left out: its hand, hovering over the block it hides,
  // is taken to carry the block away, with or without shadows (a known fault of the hand's
  // tracking, not of shadows).
  for (const auto& [scenario, phantoms] : a.phantoms_in) {
    if (scenario != "occlusion") {
      EXPECT_EQ(phantoms, 0) << scenario;
    }
  }
}

TEST(ShadowAccuracyTest, WithShadowsAsBackgroundTokensStandWhereTheyAreUnderHardAndSoftShadows) {
  PerceptionConfig config;
  config.vision.background.shadows_are_background = true;
  render::Light light = RoomLight();
  const Accuracy plain = UnderTheLight(light, config);
  Print("no shadows", plain);
  light.casts_shadows = true;
  const Accuracy hard = UnderTheLight(light, config);
  Print("hard shadows", hard);
  light.softness = 0.05;
  const Accuracy soft = UnderTheLight(light, config);
  Print("soft shadows", soft);
  ExpectTheTargets(plain);
  ExpectTheTargets(hard);
  ExpectTheTargets(soft);
  // The vision as it is by default takes a shadow for part of the object that casts it.
  const Accuracy by_default = UnderTheLight(light, {});
  Print("soft shadows, shadows not background", by_default);
  EXPECT_GT(Quantile(by_default.position, 0.5), 0.005);
}

}  // namespace
}  // namespace simrip
