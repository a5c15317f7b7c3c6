// SimRip — writing answers as CSV.
#include "analysis/csv_writer.hpp"

#include <algorithm>
#include <iterator>

#include "analysis/csv_layout.hpp"

namespace simrip {
namespace {

const std::vector<std::string> kLeadingColumns = {"episode", "file", "query", "name", "status", "row"};

std::size_t KindPosition(QueryKind kind) {
  return static_cast<std::size_t>(std::find(std::begin(kQueryKinds), std::end(kQueryKinds), kind) -
                                  std::begin(kQueryKinds));
}

}  // namespace

CsvWriter::CsvWriter(std::ostream& out, std::span<const AnalysisQuery> queries)
    : out_(out), queries_(queries), columns_(kLeadingColumns), kind_offset_(std::size(kQueryKinds), 0) {
  columns_.insert(columns_.end(), ErrorColumns().begin(), ErrorColumns().end());
  for (const QueryKind kind : kQueryKinds) {
    const bool asked = std::any_of(queries.begin(), queries.end(), [&](const AnalysisQuery& q) { return q.kind == kind; });
    if (!asked) continue;
    kind_offset_[KindPosition(kind)] = columns_.size();
    const std::vector<std::string> columns = KindColumns(kind);
    columns_.insert(columns_.end(), columns.begin(), columns.end());
  }
}

void CsvWriter::Begin() { WriteRow(columns_); }

void CsvWriter::Write(const EpisodeAnswers& answers) {
  const std::size_t leading = kLeadingColumns.size();
  const std::size_t errors = ErrorColumns().size();
  for (std::size_t i = 0; i < answers.answers.size() && i < queries_.size(); ++i) {
    const AnalysisQuery& query = queries_[i];
    const std::size_t offset = kind_offset_[KindPosition(query.kind)];
    for (const FlatRow& flat : FlattenAnswer(query.kind, answers.answers[i].body)) {
      std::vector<std::string> cells(columns_.size());
      cells[0] = answers.episode;
      cells[1] = answers.file.string();
      cells[2] = std::to_string(i);
      cells[3] = query.name.value_or("");
      cells[4] = std::to_string(answers.answers[i].status);
      cells[5] = flat.index ? std::to_string(*flat.index) : "";
      std::copy_n(flat.cells.begin(), errors, cells.begin() + static_cast<std::ptrdiff_t>(leading));
      std::copy(flat.cells.begin() + static_cast<std::ptrdiff_t>(errors), flat.cells.end(),
                cells.begin() + static_cast<std::ptrdiff_t>(offset));
      WriteRow(cells);
    }
  }
}

void CsvWriter::WriteRow(const std::vector<std::string>& cells) {
  std::string row;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i > 0) row += ',';
    row += CsvCell(cells[i]);
  }
  row += '\n';
  out_ << row;
}

std::string CsvCell(const std::string& cell) {
  if (cell.find_first_of(",\"\r\n") == std::string::npos) return cell;
  std::string quoted = "\"";
  for (const char c : cell) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  quoted += '"';
  return quoted;
}

}  // namespace simrip
