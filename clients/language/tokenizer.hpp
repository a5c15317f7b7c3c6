// SimRip — splits what a person types into lowercase words, numbers and the few punctuation
// marks the parser needs: commas and dashes bound clauses and self-corrections ("pick up the
// red ball — no — the blue one"), "=" spells a time ("at t=12").
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace simrip::language {

//! One word of an utterance.
struct Token {
  std::string text;              //!< lowercased word, numeral as written ("2.5"), or "," "-" "="
  std::optional<double> number;  //!< the value of a numeral or a number word ("two" → 2)
};

inline constexpr std::string_view kComma = ",";  //!< also what ; : . and ! become
inline constexpr std::string_view kDash = "-";   //!< "—", "–", "--" and a lone "-"

//! The tokens of `text`: contractions spelled out ("what's" → "what is", "don't" → "do not"),
//! "5s" split into "5" "s", runs of punctuation collapsed and none at either end.
std::vector<Token> Tokenize(std::string_view text);

}  // namespace simrip::language
