// SimRip — plans in words and JSON.
#include "clients/language/step_words.hpp"

#include <cctype>

#include "clients/language/phrases.hpp"

namespace simrip::language {

std::string StepWords(const PlanStep& step, const nlohmann::json& outcome, const std::vector<ObjectRecord>& objects, bool done) {
  const nlohmann::json& c = step.command;
  const std::string action = c.at("action").get<std::string>();
  if (step.optional || action == "lift") return {};
  std::string object = c.contains("object") ? c["object"].get<std::string>() : std::string();
  if (object.empty() && outcome.is_object() && outcome.contains("object") && outcome["object"].is_string()) {
    object = outcome["object"].get<std::string>();
  }
  std::string name = object.empty() ? "what I held" : object;
  for (const ObjectRecord& o : objects) {
    if (o.id == object) name = ObjectName(o);
  }
  if (action == "weigh") {
    if (!done) return "weigh " + name;
    return "weighed " + name + (outcome.contains("weight") ? ": " + Kilograms(outcome["weight"].at("value").get<double>()) : "");
  }
  if (action == "touch") return (done ? "touched " : "touch ") + name;
  if (action == "grasp") return (done ? "picked up " : "pick up ") + name;
  if (action == "put") return "put " + name + " down";
  if (action == "look_at") return (done ? "looked at " : "look at ") + name;
  if (action == "point_at") return (done ? "pointed at " : "point at ") + name;
  if (action == "release") return (done ? "dropped " : "drop ") + name;
  return action + " " + name;
}

std::string PlanSentence(const std::vector<PlanStep>& steps, const std::vector<ObjectRecord>& objects) {
  std::vector<std::string> words;
  for (const PlanStep& step : steps) {
    if (std::string w = StepWords(step, nullptr, objects, false); !w.empty()) words.push_back(w);
  }
  return words.empty() ? "There is nothing to do." : "I would " + ListOf(words) + ".";
}

nlohmann::json PlanJson(const std::vector<PlanStep>& steps) {
  nlohmann::json plan = nlohmann::json::array();
  for (const PlanStep& s : steps) plan.push_back({{"command", s.command}, {"why", s.why}, {"optional", s.optional}});
  return plan;
}

std::string Sentence(std::string text) {
  if (!text.empty()) text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
  return text;
}

}  // namespace simrip::language
