// SimRip tests — reading the project's own source tree.
#include "tests/structure/source_tree.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace simrip::testing {
namespace {

bool Skipped(const std::filesystem::path& name) {
  const std::string text = name.string();
  return text == ".git" || text == "node_modules" || text.starts_with("build");
}

}  // namespace

std::filesystem::path SourceRoot() { return SIMRIP_SOURCE_DIR; }

std::vector<std::filesystem::path> SourceFiles() {
  std::vector<std::filesystem::path> files;
  const std::filesystem::path root = SourceRoot();
  for (auto it = std::filesystem::recursive_directory_iterator(root); it != std::filesystem::recursive_directory_iterator();
       ++it) {
    if (it->is_directory() && Skipped(it->path().filename())) {
      it.disable_recursion_pending();
    } else if (it->is_regular_file()) {
      files.push_back(std::filesystem::relative(it->path(), root));
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string TextOf(const std::filesystem::path& relative) {
  std::ifstream in(SourceRoot() / relative, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string read = text.str();
  return read.find('\0') == std::string::npos ? read : "";
}

std::vector<std::string> ProductFolders() {
  std::vector<std::string> folders;
  for (const std::filesystem::path& file : SourceFiles()) {
    if (file.filename() != "CMakeLists.txt" || !file.has_parent_path()) continue;
    const std::string folder = file.parent_path().generic_string();
    const std::string top = folder.substr(0, folder.find('/'));
    if (top != "tests" && top != "bench" && top != "docs") folders.push_back(folder);
  }
  return folders;
}

std::string FolderOf(const std::filesystem::path& relative, const std::vector<std::string>& folders) {
  const std::string path = relative.generic_string();
  std::string best;
  for (const std::string& folder : folders) {
    if (path.starts_with(folder + "/") && folder.size() > best.size()) best = folder;
  }
  return best;
}

}  // namespace simrip::testing
