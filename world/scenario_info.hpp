// SimRip — how a built-in scenario of either kind (scripted or tabletop) describes itself.
#pragma once

#include <string>

namespace simrip {

struct ScenarioInfo {
  std::string name;                //!< e.g. "drag"
  std::string description;         //!< one line for people choosing one
  double default_seconds = 10.0;   //!< long enough for the script to play out and settle
};

}  // namespace simrip
