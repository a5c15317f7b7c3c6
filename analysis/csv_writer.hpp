// SimRip — answers as CSV: episode,file,query,name,status,row, the error's columns, then each
// kind's dotted columns for the kinds the queries ask (analysis/csv_layout.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "analysis/answer_writer.hpp"

namespace simrip {

class CsvWriter final : public AnswerWriter {
 public:
  //! The columns are fixed by `queries` alone: the same for every episode and every answer.
  CsvWriter(std::ostream& out, std::span<const AnalysisQuery> queries);
  //! The header row.
  void Begin() override;
  //! One row per element of each answer's samples, events or objects (csv_layout.hpp).
  void Write(const EpisodeAnswers& answers) override;

  //! The header's column names, in order.
  const std::vector<std::string>& columns() const { return columns_; }

 private:
  void WriteRow(const std::vector<std::string>& cells);

  std::ostream& out_;
  std::span<const AnalysisQuery> queries_;
  std::vector<std::string> columns_;
  //! Where each kind's columns start in a row, by the kind's position in kQueryKinds; 0 when
  //! no query is of that kind.
  std::vector<std::size_t> kind_offset_;
};

//! `cell` quoted per RFC 4180 when it holds a comma, a quote or a line break.
std::string CsvCell(const std::string& cell);

}  // namespace simrip
