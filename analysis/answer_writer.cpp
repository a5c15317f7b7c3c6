// SimRip — choosing the writer of an output format.
#include "analysis/answer_writer.hpp"

#include "analysis/csv_writer.hpp"
#include "analysis/jsonl_writer.hpp"

namespace simrip {

std::unique_ptr<AnswerWriter> MakeAnswerWriter(std::string_view format, std::ostream& out,
                                               std::span<const AnalysisQuery> queries) {
  if (format == kCsvFormat) return std::make_unique<CsvWriter>(out, queries);
  return std::make_unique<JsonlWriter>(out, queries);
}

}  // namespace simrip
