// SimRip — every scenario SimRip can record, of both kinds: scripted inputs that feed the
// mental model directly, and tabletop scenarios where the plant and Ripley's controller run
// and the model hears only the robot's sensors.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "recorder/input_source.hpp"

namespace simrip {

struct CatalogEntry {
  ScenarioInfo info;
  bool tabletop = false;  //!< runs the plant; writes ground truth beside the episode
};

const std::vector<CatalogEntry>& ScenarioCatalog();
const CatalogEntry* FindScenario(const std::string& name);

//! The input source for `name` (which must be in the catalogue). A tabletop scenario writes
//! its ground truth to `truth_path` unless that is empty.
std::unique_ptr<InputSource> MakeInputSource(const std::string& name, std::uint64_t seed,
                                             const WorldModel& model, const std::filesystem::path& truth_path);

}  // namespace simrip
