// SimRip — answers as JSON lines: {"episode","file","query","name","status","answer"}.
#pragma once

#include "analysis/answer_writer.hpp"

namespace simrip {

class JsonlWriter final : public AnswerWriter {
 public:
  JsonlWriter(std::ostream& out, std::span<const AnalysisQuery> queries) : out_(out), queries_(queries) {}
  void Begin() override {}
  //! One line per query: "query" its index from 0, "name" its label or null, "answer" the API's
  //! body as it sent it (an error's body included).
  void Write(const EpisodeAnswers& answers) override;

 private:
  std::ostream& out_;
  std::span<const AnalysisQuery> queries_;
};

}  // namespace simrip
