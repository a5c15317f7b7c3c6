// SimRip — "crowd": every combination of 5 colours, 2 sizes and 2 shapes once (20 tokens), in a
// jittered 5 × 4 grid whose cells the seed shuffles; the spacing keeps any two apart.
#include <algorithm>
#include <array>
#include <string>

#include "plant/scenarios/layout.hpp"
#include "plant/scenarios/scenario_factories.hpp"

namespace simrip {
namespace {

constexpr std::array<const char*, 5> kColours{"red", "green", "blue", "yellow", "purple"};
constexpr std::array<double, 2> kSizes{0.04, 0.06};
constexpr double kSpacing = 0.15;  //!< m between cell centres: the largest tokens (0.085 m across) stay apart
constexpr double kJitter = 0.02;

}  // namespace

Scene CrowdScene(std::uint64_t seed) {
  std::mt19937_64 random = LayoutRandom(seed);
  std::array<int, 20> cells{};
  for (int i = 0; i < 20; ++i) cells[i] = i;
  std::shuffle(cells.begin(), cells.end(), random);
  Scene scene;
  int token = 0;
  for (const char* colour : kColours) {
    for (double size : kSizes) {
      for (bool ball : {true, false}) {
        const int cell = cells[token++];
        const double x = (cell % 5 - 2) * kSpacing + Jitter(random, kJitter);
        const double y = (cell / 5 - 1.5) * kSpacing + Jitter(random, kJitter);
        std::string name = size < 0.05 ? "small " : "large ";
        name += colour;
        name += ball ? " ball" : " block";
        scene.objects.push_back(ball ? TokenBall(std::move(name), colour, size, 0.5 * size, x, y)
                                     : TokenBlock(std::move(name), colour, size, 1.5 * size, x, y));
      }
    }
  }
  return scene;
}

}  // namespace simrip
