// SimRip tests — everything the code and docs cite is in the repository: links of the
// Markdown files, paths of the tree named anywhere (query/relations.hpp, docs/SCENES.md), and
// no mention of design notes kept elsewhere.
#include <algorithm>
#include <regex>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "tests/structure/source_tree.hpp"

namespace simrip::testing {
namespace {

//! Files whose text is data rather than prose or code: fuzz corpora and the like.
bool IsData(const std::filesystem::path& file) {
  const std::string path = file.generic_string();
  return path.starts_with("tests/fuzz/corpus/") || path.starts_with("tests/fuzz/parser_corpus/");
}

//! The top-level folders of the tree ("world", "docs", ...).
std::set<std::string> TopFolders() {
  std::set<std::string> folders;
  for (const std::filesystem::path& file : SourceFiles()) {
    if (file.has_parent_path()) folders.insert(file.begin()->string());
  }
  return folders;
}

//! Whether `target` names a file of the tree, relative to the root or to `from`'s folder.
bool Exists(const std::string& target, const std::filesystem::path& from) {
  const std::filesystem::path root = SourceRoot();
  return std::filesystem::exists(root / target) || std::filesystem::exists(root / from.parent_path() / target);
}

int LineOf(const std::string& text, std::size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

TEST(CitationsTest, NoFileCitesDesignNotesKeptOutsideTheRepository) {
  const std::regex outside(R"(\bDESIGN(\.md)?\b|\bAPI\.md\b|\.\./shared\b)");
  for (const std::filesystem::path& file : SourceFiles()) {
    if (IsData(file) || file.filename() == "citations_test.cpp") continue;
    const std::string text = TextOf(file);
    for (std::sregex_iterator it(text.begin(), text.end(), outside), end; it != end; ++it) {
      ADD_FAILURE() << file.generic_string() << ":" << LineOf(text, static_cast<std::size_t>(it->position()))
                    << " cites '" << it->str() << "', which is not in the repository";
    }
  }
}

TEST(CitationsTest, EveryMarkdownLinkPointsIntoTheRepositoryOrTheWeb) {
  const std::regex link(R"(\]\(([^)\s]+)\))");
  for (const std::filesystem::path& file : SourceFiles()) {
    if (file.extension() != ".md") continue;
    const std::string text = TextOf(file);
    for (std::sregex_iterator it(text.begin(), text.end(), link), end; it != end; ++it) {
      std::string target = (*it)[1];
      if (target.starts_with("http://") || target.starts_with("https://") || target.starts_with("#")) continue;
      target = target.substr(0, target.find('#'));
      EXPECT_TRUE(Exists(target, file)) << file.generic_string() << ":" << LineOf(text, static_cast<std::size_t>(it->position()))
                                        << " links " << target << ", which is not in the repository";
    }
  }
}

TEST(CitationsTest, EveryPathOfTheTreeNamedInCodeOrDocsExists) {
  // A path that starts at a top-level folder and names a source or document file.
  const std::regex path(
      R"((^|[^\w/.:-])((?:[\w-]+/)+[\w.*-]+\.(?:hpp|cpp|md|json|sql|txt|py|js|css|html|in|sh|lua))\b)");
  const std::set<std::string> tops = TopFolders();
  for (const std::filesystem::path& file : SourceFiles()) {
    if (IsData(file)) continue;
    const std::string text = TextOf(file);
    for (std::sregex_iterator it(text.begin(), text.end(), path), end; it != end; ++it) {
      const std::string named = (*it)[2];
      if (!tops.contains(named.substr(0, named.find('/'))) || named.find('*') != std::string::npos) continue;
      EXPECT_TRUE(Exists(named, file)) << file.generic_string() << ":" << LineOf(text, static_cast<std::size_t>(it->position(2)))
                                       << " names " << named << ", which is not in the repository";
    }
  }
}

TEST(CitationsTest, EveryDocumentNamedByItsFileNameExists) {
  // BENCHMARKS.md, SCENES.md, README.md: at the root, in docs/ or beside the file naming it.
  const std::regex document(R"((^|[^\w/.-])([A-Z][A-Z_]+\.md)\b)");
  for (const std::filesystem::path& file : SourceFiles()) {
    if (IsData(file)) continue;
    const std::string text = TextOf(file);
    for (std::sregex_iterator it(text.begin(), text.end(), document), end; it != end; ++it) {
      const std::string named = (*it)[2];
      EXPECT_TRUE(Exists(named, file) || Exists("docs/" + named, file))
          << file.generic_string() << ":" << LineOf(text, static_cast<std::size_t>(it->position(2))) << " names " << named
          << ", which is not in the repository";
    }
  }
}

}  // namespace
}  // namespace simrip::testing
