// SimRip — distinguishing phrases for clarifying questions.
#include "clients/language/clarify.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

namespace simrip::language {
namespace {

const ObjectRecord* Find(const std::vector<ObjectRecord>& objects, const std::string& id) {
  for (const ObjectRecord& o : objects) {
    if (o.id == id) return &o;
  }
  return nullptr;
}

bool AllDistinct(const std::vector<std::string>& phrases) {
  return std::set<std::string>(phrases.begin(), phrases.end()).size() == phrases.size();
}

//! "the one near you" / "the one near me" for two candidates on either side of the midpoint
//! between the user and the robot.
std::vector<std::string> ByWhoIsNearer(const std::vector<const ObjectRecord*>& objects, Memory& memory, double now) {
  auto user = memory.UserHeadAt(now);
  auto robot = memory.RobotHeadAt(now);
  if (objects.size() != 2 || !user || !*user || !robot) return {};
  std::vector<std::string> phrases;
  for (const ObjectRecord* o : objects) {
    const double to_user = std::hypot(o->position[0] - (**user)[0], o->position[1] - (**user)[1]);
    const double to_robot = std::hypot(o->position[0] - (*robot)[0], o->position[1] - (*robot)[1]);
    phrases.push_back(to_user < to_robot ? "the one near you" : "the one near me");
  }
  return phrases;
}

std::vector<std::string> ByColour(const std::vector<const ObjectRecord*>& objects) {
  std::vector<std::string> phrases;
  for (const ObjectRecord* o : objects) phrases.push_back("the " + o->colour_name + " one");
  return phrases;
}

//! Left to right as the user sees them: two are "on your left" and "on your right", three
//! add "in the middle"; more are left to the ids.
std::vector<std::string> BySide(const std::vector<const ObjectRecord*>& objects, Memory& memory, double now) {
  auto frame = memory.UserFrame(now);
  if (!frame || objects.size() > 3) return {};
  std::vector<std::pair<double, std::size_t>> lateral;
  for (std::size_t i = 0; i < objects.size(); ++i) lateral.push_back({frame->InView(objects[i]->position)[1], i});
  std::sort(lateral.rbegin(), lateral.rend());  // leftmost first
  for (std::size_t i = 1; i < lateral.size(); ++i) {
    if (lateral[i - 1].first - lateral[i].first < 0.02) return {};  // too close to tell by side
  }
  static const char* const kTwo[] = {"the one on your left", "the one on your right"};
  static const char* const kThree[] = {"the one on your left", "the one in the middle", "the one on your right"};
  std::vector<std::string> phrases(objects.size());
  for (std::size_t rank = 0; rank < lateral.size(); ++rank) {
    phrases[lateral[rank].second] = objects.size() == 2 ? kTwo[rank] : kThree[rank];
  }
  return phrases;
}

}  // namespace

std::vector<std::string> DistinguishingPhrases(const std::vector<std::string>& ids, Memory& memory, double now) {
  std::vector<const ObjectRecord*> objects;
  auto present = memory.PresentAt(now);
  if (present) {
    for (const std::string& id : ids) objects.push_back(Find(*present, id));
  }
  std::vector<std::string> phrases;
  if (present && std::none_of(objects.begin(), objects.end(), [](const ObjectRecord* o) { return o == nullptr; })) {
    for (const auto& way : {ByWhoIsNearer(objects, memory, now), ByColour(objects), BySide(objects, memory, now)}) {
      if (!way.empty() && AllDistinct(way)) {
        phrases = way;
        break;
      }
    }
  }
  if (phrases.empty()) phrases.assign(ids.size(), "");
  for (std::size_t i = 0; i < ids.size(); ++i) phrases[i] = phrases[i].empty() ? ids[i] : phrases[i] + " (" + ids[i] + ")";
  return phrases;
}

std::string NamedId(const std::string& text, const std::vector<std::string>& ids) {
  std::string word;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    const char c = i < text.size() ? static_cast<char>(std::tolower(static_cast<unsigned char>(text[i]))) : ' ';
    if (std::isalnum(static_cast<unsigned char>(c))) {
      word += c;
      continue;
    }
    if (std::find(ids.begin(), ids.end(), word) != ids.end()) return word;
    word.clear();
  }
  return {};
}

}  // namespace simrip::language
