// SimRip tests — known answers for the writers' tests: two queries over one episode.
#pragma once

#include <vector>

#include "analysis/episode_answers.hpp"
#include "tests/analysis/analysis_support.hpp"

namespace simrip::analysis_testing {

inline std::vector<AnalysisQuery> WriterQueries() {
  return Queries(R"({"query":"events","type":"collided","name":"hits, all"}
{"query":"track","object":"o7","to":1})");
}

inline EpisodeAnswers WriterAnswers() {
  EpisodeAnswers answers;
  answers.file = "library/b.db";
  answers.episode = "bounce-s1";
  answers.answers.push_back(QueryAnswer{
      200, nlohmann::ordered_json::parse(
               R"({"events":[{"object":"o1","other":"o6","t":0.55,"tick":55,"type":"collided"},{"object":"o4","other":"o5","t":0.62,"tick":62,"type":"collided"}]})")});
  answers.answers.push_back(QueryAnswer{
      404, nlohmann::ordered_json::parse(R"({"error":{"code":"unknown_object","message":"no \"o7\", see /v1/objects"}})")});
  return answers;
}

}  // namespace simrip::analysis_testing
