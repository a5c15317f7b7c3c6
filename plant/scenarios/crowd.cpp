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

class CrowdScenario : public TabletopScenario {
 public:
  explicit CrowdScenario(std::uint64_t seed)
      : TabletopScenario(seed, WatchPose(ArmModel::Ripley(), {0.0, 0.0, 0.0})) {
    std::array<int, 20> cells{};
    for (int i = 0; i < 20; ++i) cells[i] = i;
    std::shuffle(cells.begin(), cells.end(), layout_random());
    int token = 0;
    for (const char* colour : kColours) {
      for (double size : kSizes) {
        for (bool ball : {true, false}) {
          const int cell = cells[token++];
          const double x = (cell % 5 - 2) * kSpacing + Jitter(kJitter);
          const double y = (cell / 5 - 1.5) * kSpacing + Jitter(kJitter);
          const std::string name = std::string(size < 0.05 ? "small " : "large ") + colour + (ball ? " ball" : " block");
          AddObject(ball ? BallOnTable(name, TokenColour(colour), size, 0.5 * size, x, y)
                         : BlockOnTable(name, TokenColour(colour), size, 1.5 * size, x, y));
        }
      }
    }
  }
};

}  // namespace

std::unique_ptr<TabletopScenario> MakeCrowdScenario(std::uint64_t seed) { return std::make_unique<CrowdScenario>(seed); }

}  // namespace simrip
