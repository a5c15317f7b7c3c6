// SimRip — answering questions from memory ("where was the red ball 5 seconds ago", "what is
// on my left", "what were you holding at the start", "where will the ball be in 2 seconds"),
// in English and as JSON.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "clients/language/grounder.hpp"
#include "clients/language/memory.hpp"
#include "clients/language/utterance.hpp"

namespace simrip::language {

struct QuestionAnswer {
  enum class Status { kAnswered, kNeedsWeights, kAmbiguous, kFailed };
  Status status = Status::kAnswered;
  std::string english;
  nlohmann::json facts;                  //!< what the answer rests on: ids, positions, times
  std::vector<std::string> referents;    //!< the objects the answer is about
  std::vector<std::string> to_weigh;     //!< kNeedsWeights
  std::vector<Candidate> candidates;     //!< kAmbiguous
};

//! Answers `utterance.question` at `now`.
QuestionAnswer AnswerQuestion(const Utterance& utterance, Grounder& grounder, Memory& memory,
                              const ColourRegions& colours, const GroundingContext& context, double now);

//! A phrase placing `object` for the speaker at `t`: "on your left, near the blue block (o2)".
std::string PlacePhrase(const ObjectRecord& object, Memory& memory, double t);

}  // namespace simrip::language
