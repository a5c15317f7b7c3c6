// SimRip — an Utterance as readable JSON: enums as snake_case strings, each description with
// its index, references between them as indexes. Used in answers and in the parser's tests.
#pragma once

#include <nlohmann/json.hpp>

#include "clients/language/utterance.hpp"

namespace simrip::language {

//! The whole utterance. Descriptions leave out absent optionals and empty lists; an action
//! names its instrument only when it has one, and put's relation only with a destination.
nlohmann::json ToJson(const Utterance& utterance);
//! One time reference: {"kind": "ago", "seconds": 5}; seconds and event only where they apply.
nlohmann::json ToJson(const TimeRef& time);

}  // namespace simrip::language
