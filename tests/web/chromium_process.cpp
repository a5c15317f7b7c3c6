// SimRip tests — a headless Chromium for driving the inspector page.
#include "tests/web/chromium_process.hpp"

#include <csignal>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

extern char** environ;

namespace simrip::testing {

using std::chrono::milliseconds;

ChromiumProcess::ChromiumProcess(const std::string& url, const std::filesystem::path& profile) : profile_(profile) {
  const std::string log = (profile / "chromium.log").string();
  const std::string user_data = "--user-data-dir=" + profile.string();
  // --no-sandbox: the tests may run as root, where chromium refuses its sandbox.
  // --disable-dev-shm-usage: containers often give /dev/shm only 64 MB, where chromium crashes.
  std::vector<std::string> args = {kChromiumPath,
                                   "--headless=new",
                                   "--no-sandbox",
                                   "--disable-dev-shm-usage",
                                   "--disable-gpu",
                                   "--remote-debugging-port=0",
                                   user_data,
                                   "--window-size=1280,900",
                                   "--no-first-run",
                                   "--no-default-browser-check",
                                   url};
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  // A group of its own: its renderer and helper processes end with it.
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  const int spawned = posix_spawn(&pid_, kChromiumPath, &files, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&files);
  if (spawned != 0) throw std::runtime_error(std::string("cannot start ") + kChromiumPath + ": " + std::strerror(spawned));
}

ChromiumProcess::~ChromiumProcess() { Stop(milliseconds(0)); }

bool ChromiumProcess::Exited() {
  if (reaped_) return true;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_) reaped_ = true;
  return reaped_;
}

std::uint16_t ChromiumProcess::DevToolsPort(milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  const std::filesystem::path file = profile_ / "DevToolsActivePort";
  while (std::chrono::steady_clock::now() < deadline) {
    if (Exited()) throw std::runtime_error("chromium ended before opening its DevTools port: " + Log());
    // Two lines (port, browser target path) once written completely.
    std::ifstream in(file);
    std::string port;
    std::string browser_path;
    if (std::getline(in, port) && std::getline(in, browser_path) && !port.empty()) {
      return static_cast<std::uint16_t>(std::stoi(port));
    }
    std::this_thread::sleep_for(milliseconds(50));
  }
  throw std::runtime_error("chromium wrote no " + file.string() + " in time: " + Log());
}

std::string ChromiumProcess::Log() const {
  std::ifstream in(profile_ / "chromium.log");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void ChromiumProcess::Stop(milliseconds timeout) {
  if (pid_ <= 0) return;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!Exited() && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(milliseconds(20));
  // The group outlives its leader while helpers run; end it in any case.
  ::kill(-pid_, SIGKILL);
  if (!reaped_) {
    int status = 0;
    waitpid(pid_, &status, 0);
    reaped_ = true;
  }
  pid_ = -1;
}

}  // namespace simrip::testing
