// SimRip — the natural-language parser: a small hand-written recursive-descent grammar from
// what a person types to an Utterance (commands, possibly conditional, or one question), with
// every referring expression in the utterance's description table.
#pragma once

#include <cstddef>
#include <expected>
#include <string>
#include <string_view>

#include "clients/language/utterance.hpp"

namespace simrip::language {

//! Why an utterance could not be parsed: an English sentence naming the word at fault.
struct ParseError {
  std::string message;
};

//! The longest utterance Parse reads; longer input is refused unread.
inline constexpr std::size_t kMaxUtteranceLength = 2000;

//! Parses one utterance: "touch the heavy blue block that was on my left", "if there is a
//! green ball, touch it", "where was the red ball 5 seconds ago".
std::expected<Utterance, ParseError> Parse(std::string_view text);

}  // namespace simrip::language
