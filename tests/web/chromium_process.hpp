// SimRip tests — a headless Chromium for driving the inspector page: launched on a URL with its own
// profile folder, its DevTools port read from that folder, and ended with its whole process
// group when it goes, so a failing test never leaves a browser behind.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>

#include <sys/types.h>

namespace simrip::testing {

//! Where scripts/setup installs Debian's chromium.
inline constexpr const char* kChromiumPath = "/usr/bin/chromium";

class ChromiumProcess {
 public:
  //! Starts chromium headless on `url` with `profile` as its user-data folder (its output goes
  //! to profile/chromium.log). Throws std::runtime_error when it cannot be spawned.
  ChromiumProcess(const std::string& url, const std::filesystem::path& profile);
  ~ChromiumProcess();
  ChromiumProcess(const ChromiumProcess&) = delete;
  ChromiumProcess& operator=(const ChromiumProcess&) = delete;

  //! The DevTools port from profile/DevToolsActivePort, once chromium has written it.
  //! Throws std::runtime_error if it has not within `timeout` or chromium ended first.
  std::uint16_t DevToolsPort(std::chrono::milliseconds timeout);
  //! What chromium wrote to its stdout and stderr so far.
  std::string Log() const;
  //! Waits up to `timeout` for chromium to end by itself (after Browser.close), then kills
  //! its process group; reaps it either way. Later calls do nothing.
  void Stop(std::chrono::milliseconds timeout);

 private:
  bool Exited();

  pid_t pid_ = -1;  //!< also its process group's id; -1 once stopped
  bool reaped_ = false;
  std::filesystem::path profile_;
};

}  // namespace simrip::testing
