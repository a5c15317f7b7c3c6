// SimRip — a query file: JSON lines, blank lines and '#' comments skipped, every line checked
// before any episode is opened.
#pragma once

#include <expected>
#include <filesystem>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/analysis_query.hpp"

namespace simrip {

//! The queries of `in`, in file order. Fails with one line per bad line, "SOURCE:LINE: reason",
//! or one line when there is no query at all; `source` names the file in those lines.
std::expected<std::vector<AnalysisQuery>, std::vector<std::string>> ReadQueries(std::istream& in,
                                                                                std::string_view source);

//! ReadQueries on the file at `path`; a file that cannot be read is one error line.
std::expected<std::vector<AnalysisQuery>, std::vector<std::string>> LoadQueries(const std::filesystem::path& path);

}  // namespace simrip
