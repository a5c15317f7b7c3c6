// SimRip tests — table-driven parser cases: an utterance and the fields of its ToJson that must
// hold. A field is a path whose first step may be a shorthand: "d1" for descriptions/1, "a0"
// for actions/0, "q" for question, "c" for condition ("d0/spatial/0/time/kind"); "#a" and "#d"
// count the actions and descriptions. An expected value is JSON ("5", "[0,1]", "true", "null")
// or, failing that, a string ("left_of"); a field ToJson leaves out reads as null.
#pragma once

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <cctype>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "clients/language/parser.hpp"
#include "clients/language/utterance_json.hpp"

namespace simrip::language::testing {

struct ParseCase {
  std::string utterance;
  std::vector<std::pair<std::string, std::string>> fields;
};

inline std::ostream& operator<<(std::ostream& out, const ParseCase& parse_case) {
  return out << '"' << parse_case.utterance << '"';
}

inline nlohmann::json::json_pointer PointerTo(const std::string& path) {
  const std::size_t slash = path.find('/');
  const std::string head = path.substr(0, slash);
  const std::string tail = slash == std::string::npos ? "" : path.substr(slash);
  std::string expanded = "/";
  if (head == "q") {
    expanded += "question";
  } else if (head == "c") {
    expanded += "condition";
  } else if (head.size() > 1 && (head[0] == 'd' || head[0] == 'a') && std::isdigit(head[1])) {
    expanded += head[0] == 'd' ? "descriptions/" : "actions/";
    expanded += head.substr(1);
  } else {
    expanded += head;
  }
  expanded += tail;
  return nlohmann::json::json_pointer(expanded);
}

inline nlohmann::json FieldOf(const nlohmann::json& parsed, const std::string& path) {
  if (path == "#a") return parsed.at("actions").size();
  if (path == "#d") return parsed.at("descriptions").size();
  const nlohmann::json::json_pointer pointer = PointerTo(path);
  return parsed.contains(pointer) ? parsed.at(pointer) : nlohmann::json();
}

//! Parses the case's utterance and checks every field it lists.
inline void ExpectParses(const ParseCase& parse_case) {
  const auto parsed = Parse(parse_case.utterance);
  ASSERT_TRUE(parsed.has_value()) << parse_case.utterance << ": " << parsed.error().message;
  const nlohmann::json json = ToJson(*parsed);
  for (const auto& [path, text] : parse_case.fields) {
    nlohmann::json expected = nlohmann::json::parse(text, nullptr, false);
    if (expected.is_discarded()) expected = text;
    EXPECT_EQ(FieldOf(json, path), expected) << "field " << path << " of " << json.dump(1);
  }
}

//! An utterance the parser must refuse, and a piece of the message it must give.
struct RefusalCase {
  std::string utterance;
  std::string message_part;
};

inline std::ostream& operator<<(std::ostream& out, const RefusalCase& refusal) {
  return out << '"' << refusal.utterance.substr(0, 60) << '"';
}

inline void ExpectRefused(const RefusalCase& refusal) {
  const auto parsed = Parse(refusal.utterance);
  ASSERT_FALSE(parsed.has_value()) << refusal.utterance << " parsed as " << ToJson(*parsed).dump(1);
  EXPECT_NE(parsed.error().message.find(refusal.message_part), std::string::npos)
      << "message: " << parsed.error().message;
}

}  // namespace simrip::language::testing
