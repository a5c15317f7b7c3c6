// SimRip — writing answers as JSON lines.
#include "analysis/jsonl_writer.hpp"

namespace simrip {

void JsonlWriter::Write(const EpisodeAnswers& answers) {
  for (std::size_t i = 0; i < answers.answers.size() && i < queries_.size(); ++i) {
    const AnalysisQuery& query = queries_[i];
    nlohmann::ordered_json line;
    line["episode"] = answers.episode;
    line["file"] = answers.file.string();
    line["query"] = i;
    line["name"] = query.name ? nlohmann::ordered_json(*query.name) : nlohmann::ordered_json(nullptr);
    line["status"] = answers.answers[i].status;
    line["answer"] = answers.answers[i].body;
    out_ << line.dump() << '\n';
  }
}

}  // namespace simrip
