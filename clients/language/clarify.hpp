// SimRip — telling candidates apart for a clarifying question: "the one near you (o2) or the
// one near me (o4)", "the red one (o1) or the blue one (o5)", "the one on your left (o3) or
// the one on your right (o6)" — the first way that gives each candidate its own words.
#pragma once

#include <string>
#include <vector>

#include "clients/language/memory.hpp"

namespace simrip::language {

//! One phrase per id, in the robot's words, each ending with the id in parentheses.
std::vector<std::string> DistinguishingPhrases(const std::vector<std::string>& ids, Memory& memory, double now);

//! The id among `ids` that `text` names as a word ("o3", "the o3 one"), or empty.
std::string NamedId(const std::string& text, const std::vector<std::string>& ids);

}  // namespace simrip::language
