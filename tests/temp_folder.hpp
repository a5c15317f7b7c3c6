// SimRip tests — fresh folders and episode paths in the temporary directory for one test's files.
#pragma once

#include <atomic>
#include <filesystem>
#include <string>
#include <system_error>

#include <unistd.h>

namespace simrip::testing {

//! A fresh folder under the system's temporary directory, removed with everything in it when
//! it goes. `stem` names it, for people looking at a left-over folder.
class TempFolder {
 public:
  explicit TempFolder(const std::string& stem = "simrip-test") {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            (stem + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

//! A fresh path in the temporary directory, removed (with WAL files, and the truth file a
//! tabletop run writes beside it) when it goes.
class TempEpisodePath {
 public:
  explicit TempEpisodePath(const std::string& stem) {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            (stem + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".db");
    Remove();
  }
  ~TempEpisodePath() { Remove(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  void Remove() {
    std::filesystem::path truth = path_;
    truth.replace_extension(".truth.db");  // as plant/truth_log's TruthPathFor names it
    for (const std::filesystem::path& file : {path_, truth}) {
      for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
        std::filesystem::remove(file.string() + suffix);
      }
    }
  }
  std::filesystem::path path_;
};

}  // namespace simrip::testing
