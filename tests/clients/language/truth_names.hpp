// SimRip tests — the model's object ids named by the plant's truth: the model never learns
// the scene's names, so the tests find each id's true object by where both put it.
#pragma once

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "clients/language/api_client.hpp"
#include "tests/clients/language/tabletop_demo.hpp"

namespace simrip::language_testing {

//! The grounding scene's script is over by this episode time (plant/scenarios/grounding.cpp).
inline constexpr double kGroundingSettled = 12.0;

class TruthNames {
 public:
  //! Maps every object the model has now to its true object, at the model's latest tick.
  TruthNames(const TabletopDemo& demo, language::ApiClient& api) : demo_(demo), api_(api) {
    auto objects = api.Get("/v1/objects?t=latest");
    if (!objects) throw std::runtime_error(objects.error().message);
    const std::int64_t tick = (*objects)["tick"].get<std::int64_t>();
    demo.WaitForTruth(tick);
    for (const nlohmann::json& o : (*objects)["objects"]) {
      if (o["status"] == "gone") continue;
      const auto p = o["position"];
      names_[o["id"].get<std::string>()] = demo.TrueNameAt({p[0].get<double>(), p[1].get<double>(), p[2].get<double>()}, tick);
    }
  }
  //! The true name of the model's `id`; an id the model made later (it re-identified an
  //! object it had lost) is named where the model has it now; "?" for an id it never had.
  std::string OfId(const nlohmann::json& id) const {
    if (!id.is_string()) return "-";
    const auto found = names_.find(id.get<std::string>());
    if (found != names_.end()) return found->second;
    auto object = api_.Get("/v1/objects/" + id.get<std::string>() + "?t=latest");
    if (!object) return "?";
    const std::int64_t tick = (*object)["tick"].get<std::int64_t>() / 10 * 10;  // a truth sample
    demo_.WaitForTruth(tick);
    const auto p = (*object)["position"];
    return names_[id.get<std::string>()] =
               demo_.TrueNameAt({p[0].get<double>(), p[1].get<double>(), p[2].get<double>()}, tick);
  }
  //! The true names of the objects a plan's steps act on, in order, each once.
  std::vector<std::string> Of(const nlohmann::json& plan) const {
    std::vector<std::string> names;
    for (const nlohmann::json& step : plan) {
      const nlohmann::json& command = step.contains("command") ? step["command"] : step;
      if (!command.contains("object")) continue;
      const std::string name = OfId(command["object"]);
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
    return names;
  }
  //! The true names of ids, in order.
  std::vector<std::string> OfIds(const nlohmann::json& ids) const {
    std::vector<std::string> names;
    for (const nlohmann::json& id : ids) names.push_back(OfId(id));
    return names;
  }

 private:
  const TabletopDemo& demo_;
  language::ApiClient& api_;
  mutable std::map<std::string, std::string> names_;
};

}  // namespace simrip::language_testing
