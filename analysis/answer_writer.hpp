// SimRip — where a batch's answers go: JSON lines or CSV, one record per (episode, query).
#pragma once

#include <memory>
#include <ostream>
#include <span>
#include <string_view>

#include "analysis/analysis_query.hpp"
#include "analysis/episode_answers.hpp"

namespace simrip {

class AnswerWriter {
 public:
  virtual ~AnswerWriter() = default;
  //! Writes what comes before any answer (CSV's header).
  virtual void Begin() = 0;
  //! Writes one file's answers, one per query; a file without answers writes nothing.
  virtual void Write(const EpisodeAnswers& answers) = 0;
};

//! The output formats `--format` takes.
inline constexpr std::string_view kJsonlFormat = "jsonl";
inline constexpr std::string_view kCsvFormat = "csv";

//! A writer of `format` (kJsonlFormat or kCsvFormat) onto `out` for answers to `queries`,
//! which must outlive it.
std::unique_ptr<AnswerWriter> MakeAnswerWriter(std::string_view format, std::ostream& out,
                                               std::span<const AnalysisQuery> queries);

}  // namespace simrip
