// SimRip — colour words for the vision's mean colours: the token colours by name under the
// renderer's whole shading range, greys by lightness, and the chroma a shaded face keeps.
#include "perception/colour_names.hpp"

#include <gtest/gtest.h>

namespace simrip {
namespace {

std::array<std::uint8_t, 3> Shaded(const std::array<std::uint8_t, 3>& rgb, double intensity) {
  std::array<std::uint8_t, 3> out{};
  for (int c = 0; c < 3; ++c) out[c] = static_cast<std::uint8_t>(rgb[c] * intensity);
  return out;
}

TEST(ColourNamesTest, NamesTheTokenColoursHoweverTheyAreLit) {
  const std::vector<std::pair<std::string, std::array<std::uint8_t, 3>>> tokens{
      {"red", {200, 30, 30}}, {"green", {30, 170, 50}}, {"blue", {40, 60, 220}},
      {"yellow", {230, 210, 40}}, {"purple", {140, 40, 170}}};
  for (const auto& [name, rgb] : tokens) {
    for (const double intensity : {0.35, 0.6, 1.0}) {
      EXPECT_EQ(NameColour(LabOfRgb(Shaded(rgb, intensity))).name, name) << name << " at " << intensity;
    }
  }
}

TEST(ColourNamesTest, ShadingScalesTheChromaWithTheLightness) {
  for (const auto& rgb : {std::array<std::uint8_t, 3>{200, 30, 30}, {40, 60, 220}, {30, 170, 50}}) {
    const Eigen::Vector3d lit = LabOfRgb(rgb);
    // Down to the renderer's ambient light, the darkest face a token shows.
    for (const double intensity : {0.35, 0.5, 0.7}) {
      const Eigen::Vector3d dim = LabOfRgb(Shaded(rgb, intensity));
      const Eigen::Vector2d chroma(dim[1] - 128.0, dim[2] - 128.0);
      const double scaled = (ChromaAtLightness(lit, dim[0]) - chroma).norm();
      const double unscaled = (Eigen::Vector2d(lit[1] - 128.0, lit[2] - 128.0) - chroma).norm();
      EXPECT_LT(scaled, 10.0) << int(rgb[0]) << " at " << intensity;
      EXPECT_LT(scaled, unscaled / 4.0) << int(rgb[0]) << " at " << intensity;
    }
  }
}

TEST(ColourNamesTest, GreysAreNamedByLightness) {
  EXPECT_EQ(NameColour(LabOfRgb({20, 20, 22})).name, "black");
  EXPECT_EQ(NameColour(LabOfRgb({128, 128, 130})).name, "grey");
  EXPECT_EQ(NameColour(LabOfRgb({245, 245, 240})).name, "white");
}

TEST(ColourNamesTest, TheRgbIsTheMeanColourBack) {
  const Color colour = NameColour(LabOfRgb({40, 60, 220}));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(colour.rgb[c], (std::array<int, 3>{40, 60, 220})[c], 3);
}

}  // namespace
}  // namespace simrip
