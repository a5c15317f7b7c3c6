// SimRip tests — reading the project's own source tree: its files, their text, and the
// product folders (each with a CMakeLists.txt of its own).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace simrip::testing {

//! The repository's root (the CMake source directory).
std::filesystem::path SourceRoot();

//! Every file of the tree as a path relative to the root, sorted: no .git, no build folders
//! (build*), no node_modules.
std::vector<std::filesystem::path> SourceFiles();

//! The file's text; "" when it holds a NUL byte (binary).
std::string TextOf(const std::filesystem::path& relative);

//! The folders, relative to the root, that build a library or the program: each holds a
//! CMakeLists.txt, outside tests/, bench/ and docs/ ("world", "plant/scenarios", ...).
std::vector<std::string> ProductFolders();

//! The product folder that holds `relative` (the deepest one), or "" when none does.
std::string FolderOf(const std::filesystem::path& relative, const std::vector<std::string>& folders);

}  // namespace simrip::testing
