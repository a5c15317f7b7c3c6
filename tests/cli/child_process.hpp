// SimRip tests — running a child process with its stdout and stderr on pipes, every wait bounded.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include <sys/types.h>

namespace simrip::testing {

using std::chrono::milliseconds;

//! How a child ended: exited with `code`, or killed by `signal`; `timed_out` when it had to be
//! killed because it did not end in time (then code is -1).
struct ChildExit {
  int code = -1;
  int signal = 0;
  bool timed_out = false;
  std::string out;  //!< what it wrote to stdout and nobody had read line by line
  std::string err;  //!< everything it wrote to stderr
};

//! One spawned process. Killed (SIGKILL) and reaped when it goes if still running, so a
//! failing test never leaves a server behind.
class ChildProcess {
 public:
  //! Spawns `argv[0]` with `argv`, stdin from /dev/null. Throws std::runtime_error on failure.
  explicit ChildProcess(const std::vector<std::string>& argv);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  //! The next line of stdout without its newline; nullopt on EOF or when `timeout` passes.
  std::optional<std::string> ReadLine(milliseconds timeout);
  //! Sends `signal` to the child (if it is still running).
  void Signal(int signal);
  //! Waits for the child to end, collecting the rest of its output; past `timeout` kills it.
  ChildExit Wait(milliseconds timeout);
  pid_t pid() const { return pid_; }

 private:
  //! Reads what is available on the pipes, waiting at most `timeout`; false once both are closed.
  bool Pump(milliseconds timeout);

  pid_t pid_ = -1;
  bool reaped_ = false;
  int out_fd_ = -1;
  int err_fd_ = -1;
  std::string out_;  //!< stdout read but not yet handed out as a line
  std::string err_;
};

//! Runs a command to its end (bounded by `timeout`) and answers how it ended.
ChildExit Run(const std::vector<std::string>& argv, milliseconds timeout = milliseconds(10000));

}  // namespace simrip::testing
