// SimRip — a batch's progress on stderr: a bar redrawn in place on a terminal, plain lines
// otherwise, at most a few a second either way.
#pragma once

#include <chrono>
#include <cstddef>
#include <ostream>
#include <string_view>

namespace simrip {

class Progress {
 public:
  //! Reports on `out` about `total` episodes; `terminal` draws the bar, else plain lines
  //! "analyze: 12/50 episodes, 3 failed". Updates closer than `interval` are not shown.
  Progress(std::ostream& out, bool terminal, std::size_t total,
           std::chrono::milliseconds interval = std::chrono::milliseconds(250));

  //! `done` episodes finished, `failed` of them failed; shown unless shown too recently.
  void Update(std::size_t done, std::size_t failed);
  //! A line of its own (a skipped file), kept clear of the bar.
  void Note(std::string_view line);
  //! The last state, shown unless it is already the last line; on a terminal the bar's line
  //! is then ended.
  void Finish(std::size_t done, std::size_t failed);

 private:
  void Show(std::size_t done, std::size_t failed);

  std::ostream& out_;
  bool terminal_;
  std::size_t total_;
  std::chrono::milliseconds interval_;
  std::chrono::steady_clock::time_point last_shown_{};
  bool shown_ = false;
  //! Plain lines only: a note came after the last state shown, so the final one is shown again.
  bool noted_since_shown_ = false;
  std::size_t shown_done_ = 0;
  std::size_t shown_failed_ = 0;
};

}  // namespace simrip
