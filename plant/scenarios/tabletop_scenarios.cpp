// SimRip — the registry: names, descriptions and default lengths beside each factory.
#include "plant/scenarios/tabletop_scenarios.hpp"

#include "plant/scenarios/scenario_factories.hpp"

namespace simrip {
namespace {

struct Entry {
  ScenarioInfo info;
  std::unique_ptr<TabletopScenario> (*make)(std::uint64_t);
};

const std::vector<Entry>& Entries() {
  static const std::vector<Entry> kEntries{
      {{"drag", "the user's hand hooks a ball and pulls it across the table toward the user's edge", 8.0},
       &MakeDragScenario},
      {{"roll_out", "the robot sees a block, turns away; the user's hand flicks a ball out of view into the block",
        9.0},
       &MakeRollOutScenario},
      {{"look_around", "the robot turns its head left, right and back, so objects leave and re-enter its view",
        11.0},
       &MakeLookAroundScenario},
      {{"occlusion", "the user's hand hovers between the camera and a block for a while, then withdraws", 6.0},
       &MakeOcclusionScenario},
      {{"weigh", "two look-alike blocks of 0.1 and 0.2 kg; the robot weighs each in turn", 40.0},
       &MakeWeighScenario},
      {{"crowd", "20 tokens (5 colours, 2 sizes, balls and blocks) laid out apart on the table", 2.0},
       &MakeCrowdScenario},
      {{"user_moves", "the user walks to another seat along the far side while the objects stay put", 6.0},
       &MakeUserMovesScenario},
      {{"glance_and_drag",
        "the robot glances at the user, then watches five tokens while the user drags the red ball toward their edge",
        10.0},
       &MakeGlanceAndDragScenario},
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

std::unique_ptr<TabletopScenario> MakeTabletopScenario(std::string_view name, std::uint64_t seed) {
  for (const Entry& entry : Entries()) {
    if (entry.info.name == name) return entry.make(seed);
  }
  return nullptr;
}

}  // namespace simrip
