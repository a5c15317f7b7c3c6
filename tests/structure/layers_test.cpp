// SimRip tests — the folder graph runs one way. docs/ARCHITECTURE.md's `layers` block lists,
// for every product folder, the folders it may include and link; these tests fail when a
// folder includes or links another outside its list, when the lists would let the graph run
// back up (a cycle), and when a folder is missing from the block.
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/structure/source_tree.hpp"

namespace simrip::testing {
namespace {

using Layers = std::map<std::string, std::set<std::string>>;

//! The `layers` block of docs/ARCHITECTURE.md: "folder: allowed allowed ..." per line.
Layers DocumentedLayers() {
  const std::string text = TextOf("docs/ARCHITECTURE.md");
  const std::size_t start = text.find("```layers\n");
  EXPECT_NE(start, std::string::npos) << "docs/ARCHITECTURE.md has no ```layers block";
  if (start == std::string::npos) return {};
  const std::size_t end = text.find("```", start + 10);
  std::istringstream lines(text.substr(start + 10, end - start - 10));
  Layers layers;
  for (std::string line; std::getline(lines, line);) {
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::set<std::string>& allowed = layers[line.substr(0, colon)];
    std::istringstream names(line.substr(colon + 1));
    for (std::string name; names >> name;) allowed.insert(name);
  }
  return layers;
}

//! Everything `folder` reaches through the allowed lists.
std::set<std::string> Reach(const Layers& layers, const std::string& folder) {
  std::set<std::string> reached;
  std::vector<std::string> open{folder};
  while (!open.empty()) {
    const std::string next = open.back();
    open.pop_back();
    const auto found = layers.find(next);
    if (found == layers.end()) continue;
    for (const std::string& dependency : found->second) {
      if (reached.insert(dependency).second) open.push_back(dependency);
    }
  }
  return reached;
}

bool IsSource(const std::filesystem::path& file) {
  const std::string extension = file.extension().string();
  return extension == ".cpp" || extension == ".hpp" || extension == ".in";
}

TEST(LayersTest, EveryProductFolderIsInTheBlockAndNothingElse) {
  const Layers layers = DocumentedLayers();
  std::set<std::string> documented;
  for (const auto& [folder, allowed] : layers) documented.insert(folder);
  const std::vector<std::string> folders = ProductFolders();
  EXPECT_EQ(documented, std::set<std::string>(folders.begin(), folders.end()));
  for (const auto& [folder, allowed] : layers) {
    for (const std::string& dependency : allowed) EXPECT_TRUE(layers.contains(dependency)) << folder << ": " << dependency;
  }
}

TEST(LayersTest, TheAllowedGraphRunsOneWay) {
  const Layers layers = DocumentedLayers();
  for (const auto& [folder, allowed] : layers) {
    EXPECT_FALSE(Reach(layers, folder).contains(folder)) << folder << " may reach itself: the layers have a cycle";
  }
}

TEST(LayersTest, EachFolderIncludesOnlyWhatItsLayerAllows) {
  const Layers layers = DocumentedLayers();
  const std::vector<std::string> folders = ProductFolders();
  const std::regex include(R"(^\s*#\s*include\s+"([^"]+)\")");
  for (const std::filesystem::path& file : SourceFiles()) {
    const std::string folder = FolderOf(file, folders);
    if (folder.empty() || !IsSource(file)) continue;
    std::istringstream lines(TextOf(file));
    int number = 0;
    for (std::string line; std::getline(lines, line);) {
      ++number;
      std::smatch match;
      if (!std::regex_search(line, match, include)) continue;
      const std::string target = match[1];
      const std::string top = target.substr(0, target.find('/'));
      EXPECT_FALSE(top == "tests" || top == "bench") << file.generic_string() << ":" << number << " includes " << target;
      const std::string included = FolderOf(target, folders);
      if (included.empty() || included == folder) continue;
      const auto allowed = layers.find(folder);
      EXPECT_TRUE(allowed != layers.end() && allowed->second.contains(included))
          << file.generic_string() << ":" << number << " includes " << target << ", but " << folder << " may not include "
          << included << " (docs/ARCHITECTURE.md, layers)";
    }
  }
}

TEST(LayersTest, EachFolderLinksOnlyWhatItsLayerAllows) {
  const Layers layers = DocumentedLayers();
  const std::vector<std::string> folders = ProductFolders();
  // Which folder builds each target.
  std::map<std::string, std::string> built_in;
  const std::regex declared(R"((?:add_library|add_executable)\(\s*(simrip\w*))");
  for (const std::string& folder : folders) {
    const std::string text = TextOf(std::filesystem::path(folder) / "CMakeLists.txt");
    for (std::sregex_iterator it(text.begin(), text.end(), declared), end; it != end; ++it) built_in[(*it)[1]] = folder;
  }
  const std::regex links(R"(target_link_libraries\(([^)]*)\))");
  const std::regex target(R"(\bsimrip\w*)");
  for (const std::string& folder : folders) {
    const std::string text = TextOf(std::filesystem::path(folder) / "CMakeLists.txt");
    for (std::sregex_iterator it(text.begin(), text.end(), links), end; it != end; ++it) {
      const std::string arguments = (*it)[1];
      for (std::sregex_iterator name(arguments.begin(), arguments.end(), target); name != end; ++name) {
        const auto owner = built_in.find(name->str());
        ASSERT_NE(owner, built_in.end()) << folder << " links " << name->str() << ", which no product folder builds";
        if (owner->second == folder) continue;
        EXPECT_TRUE(layers.at(folder).contains(owner->second))
            << folder << "/CMakeLists.txt links " << name->str() << " (" << owner->second << "), outside its layers";
      }
    }
  }
}

TEST(LayersTest, TheRealRobotPathNeedsNoSimulatorAndTheLanguageClientOnlyTheApi) {
  const Layers layers = DocumentedLayers();
  for (const std::string path : {"recorder", "perception", "sensing"}) {
    const std::set<std::string> reached = Reach(layers, path);
    for (const std::string simulator : {"plant", "plant/scenarios", "control", "tabletop"}) {
      EXPECT_FALSE(reached.contains(simulator)) << path << " would reach " << simulator;
    }
  }
  EXPECT_TRUE(Reach(layers, "clients/language").empty()) << "the language client reaches the server over HTTP only";
}

}  // namespace
}  // namespace simrip::testing
