// SimRip — the English and JSON of plans: "I would look at the blue ball (o5) and touch it",
// "Weighed the green ball (o1): 0.05 kg, then touched ...".
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "clients/language/memory.hpp"
#include "clients/language/planner.hpp"

namespace simrip::language {

//! One step in words: planned ("touch the blue ball (o5)") or done ("touched the blue ball
//! (o5)", "weighed the green ball (o1): 0.05 kg" with the outcome's reading); empty for the
//! steps a person would not name (lift after grasp, the refreshing looks).
std::string StepWords(const PlanStep& step, const nlohmann::json& outcome, const std::vector<ObjectRecord>& objects, bool done);

//! "I would look at ..., touch ... and ..." for a plan that is not carried out.
std::string PlanSentence(const std::vector<PlanStep>& steps, const std::vector<ObjectRecord>& objects);

//! [{"command": ..., "why": ..., "optional": bool}] — every plan in answers has this shape.
nlohmann::json PlanJson(const std::vector<PlanStep>& steps);

//! The first letter upper case.
std::string Sentence(std::string text);

}  // namespace simrip::language
