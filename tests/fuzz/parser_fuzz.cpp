// SimRip — libFuzzer target over the language client's parser: arbitrary bytes as an
// utterance. Parsing may refuse anything; crashing, a sanitizer report, an exception, or a
// parse whose indexes point outside its own description table is the finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "clients/language/parser.hpp"
#include "clients/language/utterance_json.hpp"

namespace {

using namespace simrip::language;

void CheckIndex(int index, const Utterance& u, bool may_be_none) {
  if (index == -1 && may_be_none) return;
  if (index < 0 || static_cast<std::size_t>(index) >= u.descriptions.size()) std::abort();
}

void CheckIndexes(const Utterance& u) {
  for (const Description& d : u.descriptions) {
    for (int i : d.except) CheckIndex(i, u, false);
    for (int i : d.parts) CheckIndex(i, u, false);
    for (const SpatialClause& c : d.spatial) {
      for (int i : c.refs) CheckIndex(i, u, false);
      CheckIndex(c.time.event_object, u, true);
    }
  }
  for (const Action& a : u.actions) {
    CheckIndex(a.object, u, true);
    CheckIndex(a.instrument, u, true);
    for (int i : a.destination) CheckIndex(i, u, false);
  }
  if (u.condition) CheckIndex(u.condition->description, u, false);
  if (u.question) CheckIndex(u.question->subject, u, true);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto parsed = Parse(text);
  if (parsed) {
    CheckIndexes(*parsed);
    (void)ToJson(*parsed).dump();
  }
  return 0;
}
