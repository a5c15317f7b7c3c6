// SimRip — one episode file's answers to every query of a batch, through the API's handler.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/analysis_query.hpp"
#include "analysis/episode_files.hpp"

namespace simrip {

//! The API's answer to one query: its HTTP status and its JSON body, keys in the body's order.
struct QueryAnswer {
  int status = 200;
  nlohmann::ordered_json body;
};

struct EpisodeAnswers {
  enum class Outcome {
    kAnswered,     //!< every query has its answer (4xx answers included)
    kNotAnEpisode, //!< a file in a folder that is no episode: passed over, not a failure
    kFailed,       //!< the file did not open, or failed under a query (a 5xx answer)
  };
  std::filesystem::path file;
  std::string episode;               //!< the episode's id; empty when it did not open
  std::vector<QueryAnswer> answers;  //!< one per query, in query order; empty when it did not open
  Outcome outcome = Outcome::kAnswered;
  std::string note;  //!< for kNotAnEpisode and kFailed: "skipped FILE: why" or "failed FILE: ..."
};

//! Opens `file` read-only and answers each query by calling Handle on it, exactly as the HTTP
//! API answers that request. Never throws.
EpisodeAnswers AnswerEpisode(const EpisodeFile& file, std::span<const AnalysisQuery> queries);

}  // namespace simrip
