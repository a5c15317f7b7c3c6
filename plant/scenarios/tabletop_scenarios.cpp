// SimRip — the registry: names, descriptions and default lengths beside each scene's builder.
#include "plant/scenarios/tabletop_scenarios.hpp"

#include "plant/scenarios/scenario_factories.hpp"

namespace simrip {
namespace {

struct Entry {
  ScenarioInfo info;
  Scene (*lay_out)(std::uint64_t);
};

const std::vector<Entry>& Entries() {
  static const std::vector<Entry> kEntries{
      {{"drag", "the user's hand hooks a ball and pulls it across the table toward the user's edge", 8.0},
       &DragScene},
      {{"roll_out", "the robot sees a block, turns away; the user's hand flicks a ball out of view into the block",
        9.0},
       &RollOutScene},
      {{"look_around", "the robot turns its head left, right and back, so objects leave and re-enter its view",
        11.0},
       &LookAroundScene},
      {{"occlusion", "the user's hand hovers between the camera and a block for a while, then withdraws", 6.0},
       &OcclusionScene},
      {{"weigh", "two look-alike blocks of 0.1 and 0.2 kg; the robot weighs each in turn", 40.0}, &WeighScene},
      {{"crowd", "20 tokens (5 colours, 2 sizes, balls and blocks) laid out apart on the table", 2.0}, &CrowdScene},
      {{"user_moves", "the user walks to another seat along the far side while the objects stay put", 6.0},
       &UserMovesScene},
      {{"glance_and_drag",
        "the robot glances at the user, then watches five tokens while the user drags the red ball toward their edge",
        10.0},
       &GlanceAndDragScene},
      {{"grounding",
        "three look-alike blue blocks, one light, among distractors; the robot glances at the user, who then moves "
        "to the other end of the far side",
        12.0},
       &GroundingScene},
  };
  return kEntries;
}

}  // namespace

const std::vector<ScenarioInfo>& TabletopScenarios() {
  static const std::vector<ScenarioInfo> kInfos = [] {
    std::vector<ScenarioInfo> infos;
    for (const Entry& entry : Entries()) infos.push_back(entry.info);
    return infos;
  }();
  return kInfos;
}

std::optional<Scene> BuiltInScene(std::string_view name, std::uint64_t seed) {
  for (const Entry& entry : Entries()) {
    if (entry.info.name != name) continue;
    Scene scene = entry.lay_out(seed);
    scene.name = entry.info.name;
    scene.description = entry.info.description;
    scene.seconds = entry.info.default_seconds;
    return scene;
  }
  return std::nullopt;
}

std::unique_ptr<TabletopScenario> MakeSceneScenario(const Scene& scene, std::uint64_t seed) {
  return std::make_unique<TabletopScenario>(scene, seed);
}

std::unique_ptr<TabletopScenario> MakeTabletopScenario(std::string_view name, std::uint64_t seed) {
  const std::optional<Scene> scene = BuiltInScene(name, seed);
  return scene ? MakeSceneScenario(*scene, seed) : nullptr;
}

}  // namespace simrip
