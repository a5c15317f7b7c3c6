// SimRip — the English the client speaks back: names of objects and kinds, the speaker's
// words turned to the robot's person ("my left" → "your left"), quantities.
#pragma once

#include <string>
#include <vector>

#include "clients/language/memory.hpp"
#include "clients/language/utterance.hpp"

namespace simrip::language {

//! "red ball", "small blue block", "thing": the kind a description asks for, without clauses.
std::string KindPhrase(const Description& d);
//! The description's words without their determiner, in the robot's person: "heavy blue
//! block that was on your left".
std::string Bare(const Description& d);
//! A spatial clause in the robot's words: "on your left", "left of the red ball", "between
//! the ball and the block".
std::string ClausePhrase(const Utterance& utterance, const SpatialClause& clause);
//! The speaker's words in the robot's person: my ↔ your, me ↔ you, I → you.
std::string SwapPerson(const std::string& words);
//! `text` in lower case (ASCII).
std::string Lowercase(std::string text);
//! "the blue block (o3)".
std::string ObjectName(const ObjectRecord& object);
//! "the red ball (o1), the blue block (o3) and the green ball (o4)"; "nothing" when empty.
std::string ListOf(const std::vector<std::string>& names);
std::string Kilograms(double kg);  //!< "0.21 kg"
std::string Seconds(double s);     //!< "12.5 s"
std::string Metres(const Point& p);  //!< "(0.12, -0.30)"

}  // namespace simrip::language
