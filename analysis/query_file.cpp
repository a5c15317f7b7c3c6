// SimRip — reading a query file line by line.
#include "analysis/query_file.hpp"

#include <fstream>

#include "analysis/query_line.hpp"

namespace simrip {
namespace {

bool IsSkipped(std::string_view line) {
  const std::size_t first = line.find_first_not_of(" \t");
  return first == std::string_view::npos || line[first] == '#';
}

}  // namespace

std::expected<std::vector<AnalysisQuery>, std::vector<std::string>> ReadQueries(std::istream& in,
                                                                                std::string_view source) {
  std::vector<AnalysisQuery> queries;
  std::vector<std::string> errors;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.ends_with('\r')) line.pop_back();
    if (IsSkipped(line)) continue;
    auto query = ParseQueryLine(line, number);
    if (query) {
      queries.push_back(std::move(*query));
      continue;
    }
    std::string error(source);
    error += ':';
    error += std::to_string(number);
    error += ": ";
    error += query.error();
    errors.push_back(std::move(error));
  }
  if (errors.empty() && queries.empty()) {
    std::string error(source);
    error += ": no queries; give one JSON object per line, e.g. {\"query\":\"world\",\"t\":\"latest\"}";
    errors.push_back(std::move(error));
  }
  if (!errors.empty()) return std::unexpected(std::move(errors));
  return queries;
}

std::expected<std::vector<AnalysisQuery>, std::vector<std::string>> LoadQueries(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) {
    std::string error = path.string();
    error += ": cannot read the query file; check the path";
    return std::unexpected(std::vector<std::string>{std::move(error)});
  }
  return ReadQueries(in, path.string());
}

}  // namespace simrip
