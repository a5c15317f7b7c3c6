// SimRip — the client's English phrases.
#include "clients/language/phrases.hpp"

#include <cctype>
#include <cstdio>
#include <sstream>

namespace simrip::language {

std::string KindPhrase(const Description& d) {
  std::string phrase;
  if (d.size) phrase += *d.size == Description::Size::kSmall ? "small " : "large ";
  if (d.colour) phrase += *d.colour + " ";
  switch (d.shape) {
    case Description::Shape::kBall: phrase += "ball"; break;
    case Description::Shape::kBlock: phrase += "block"; break;
    case Description::Shape::kAny: phrase += d.colour || d.size ? "object" : "thing"; break;
  }
  return phrase;
}

std::string SwapPerson(const std::string& words) {
  std::istringstream in(words);
  std::string word, out;
  while (in >> word) {
    if (word == "my") word = "your";
    else if (word == "your") word = "my";
    else if (word == "me") word = "you";
    else if (word == "you") word = "me";
    else if (word == "i") word = "you";
    else if (word == "mine") word = "yours";
    else if (word == "yours") word = "mine";
    if (!out.empty()) out += ' ';
    out += word;
  }
  return out;
}

std::string Bare(const Description& d) {
  std::string text = d.text.empty() ? KindPhrase(d) : d.text;
  for (const char* determiner : {"the ", "a ", "an ", "any ", "some ", "all the ", "all ", "every ", "each "}) {
    if (text.starts_with(determiner)) {
      text.erase(0, std::string(determiner).size());
      break;
    }
  }
  return SwapPerson(text);
}

std::string ClausePhrase(const Utterance& utterance, const SpatialClause& clause) {
  const bool robot = clause.body.value_or(clause.viewer) == Perspective::kRobot;
  const std::string body = robot ? "me" : "you";
  const std::string side = robot ? "my " : "your ";
  const auto ref = [&](std::size_t i) {
    return clause.refs.size() > i ? "the " + Bare(utterance.descriptions[static_cast<std::size_t>(clause.refs[i])]) : body;
  };
  switch (clause.relation) {
    case Relation::kLeftOf: return clause.refs.empty() ? "on " + side + "left" : "left of " + ref(0);
    case Relation::kRightOf: return clause.refs.empty() ? "on " + side + "right" : "right of " + ref(0);
    case Relation::kInFrontOf: return "in front of " + ref(0);
    case Relation::kBehind: return "behind " + ref(0);
    case Relation::kNear: return "near " + ref(0);
    case Relation::kFar: return "far from " + ref(0);
    case Relation::kClosestTo: return "closest to " + ref(0);
    case Relation::kBetween: return "between " + ref(0) + " and " + ref(1);
  }
  return "there";
}

std::string Lowercase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::string ObjectName(const ObjectRecord& object) {
  return "the " + object.colour_name + " " + object.shape + " (" + object.id + ")";
}

std::string ListOf(const std::vector<std::string>& names) {
  if (names.empty()) return "nothing";
  std::string list = names.front();
  for (std::size_t i = 1; i < names.size(); ++i) list += (i + 1 == names.size() ? " and " : ", ") + names[i];
  return list;
}

std::string Kilograms(double kg) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f kg", kg);
  return text;
}

std::string Seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", s);
  return text;
}

std::string Metres(const Point& p) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.2f, %.2f)", p[0], p[1]);
  return text;
}

}  // namespace simrip::language
