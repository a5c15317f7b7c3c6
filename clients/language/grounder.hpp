// SimRip — grounding a referring expression in the server's memory: which objects "the heavy
// blue block that was on my left" picks out, with a score for each. Every word is a test
// against what the model perceived or did: colour against the learned colour regions, shape
// and size against the vision's reports, spatial words against /v1/relations from the
// speaker's (or the robot's) view at the time the tense names, "heavy" against the weighing
// procedure's readings, "that you were holding" against the robot's events.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "clients/language/colour_regions.hpp"
#include "clients/language/memory.hpp"
#include "clients/language/utterance.hpp"

namespace simrip::language {

struct Candidate {
  std::string id;
  double score = 0.0;  //!< in (0, 1]: the product of each word's fit
};

struct Grounding {
  enum class Status {
    kResolved,      //!< `referents` are what the words pick out
    kNeedsWeights,  //!< the words need weights the model has not measured: weigh `to_weigh`
    kAmbiguous,     //!< a definite description fits several `candidates` about equally
    kNone,          //!< nothing fits (a false presupposition): `explanation` says why
    kFailed,        //!< the server could not answer: `explanation` says why
  };
  Status status = Status::kNone;
  std::vector<Candidate> referents;
  std::vector<Candidate> candidates;  //!< everything that fitted, best first
  std::vector<std::string> to_weigh;
  std::string explanation;
};

//! What earlier words already settled: "it" and the descriptions a condition bound.
struct GroundingContext {
  std::vector<std::string> it;            //!< the conversation's last referents
  std::map<int, std::vector<std::string>> bound;  //!< description index → ids
};

class Grounder {
 public:
  Grounder(Memory& memory, const ColourRegions& colours) : memory_(memory), colours_(colours) {}

  //! Grounds `utterance.descriptions[index]` among the objects present at `t`.
  Grounding Ground(const Utterance& utterance, int index, double t, const GroundingContext& context);

  //! The time a clause or question's TimeRef names, relative to `now`; nullopt with the
  //! reason in `why` when it names an event that never happened.
  std::optional<double> Resolve(const TimeRef& time, const Utterance& utterance, double now,
                                const GroundingContext& context, std::string& why);

 private:
  using Scores = std::map<std::string, double>;

  Grounding GroundJoined(const Utterance& utterance, const Description& d, double t, const GroundingContext& context);
  Grounding GroundPronoun(const GroundingContext& context, double t);
  //! Each object's fit to the words of shape and colour; those that miss are left out.
  Scores ShapeAndColourFits(const Description& d, const std::vector<ObjectRecord>& objects) const;
  //! The ids `index` refers to, as a reference of a relation (one each, definite).
  std::expected<std::vector<std::string>, Grounding> References(const Utterance& utterance, const std::vector<int>& refs,
                                                                double t, const GroundingContext& context);
  //! Multiplies each candidate's score by the clause's fit; false with `failure` set when
  //! the server could not answer.
  bool ApplySpatial(const Utterance& utterance, const SpatialClause& clause, double t, const GroundingContext& context,
                    Scores& scores, Grounding& failure);
  std::expected<Scores, ApiError> SpatialAt(const SpatialClause& clause, const std::vector<std::string>& refs, double t);
  bool ApplyHistory(const Utterance& utterance, const HistoryClause& clause, double t, const GroundingContext& context,
                    Scores& scores, Grounding& failure);
  //! Removes what "except" names; false with `failure` set when that needs weights or fails.
  bool ApplyExcept(const Utterance& utterance, int except, double t, const GroundingContext& context, Scores& scores,
                   Grounding& failure);
  void ApplySize(Description::Size size, const std::vector<ObjectRecord>& objects, Scores& scores) const;
  //! Keeps those of the weight named, the heavier scoring higher for heavy (the lighter for
  //! light); false with `failure` set to the weighing needed or to why none is of that weight.
  bool ApplyWeight(Description::Weight weight, const std::vector<ObjectRecord>& objects, Scores& scores,
                   Grounding& failure) const;
  //! Picks the superlative's or ordinal's one, or the weights it needs.
  Grounding ApplyRank(const Utterance& utterance, const Description& d, double t, const GroundingContext& context,
                      const std::vector<ObjectRecord>& objects, std::vector<Candidate> ranked);

  Memory& memory_;
  const ColourRegions& colours_;
};

//! The candidates sorted best first, ties by id: the order every answer lists them in.
std::vector<Candidate> SortedCandidates(const std::map<std::string, double>& scores);

}  // namespace simrip::language
