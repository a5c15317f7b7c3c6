// SimRip — drawing a batch's progress.
#include "analysis/progress.hpp"

#include <string>

namespace simrip {
namespace {

constexpr std::size_t kBarWidth = 30;

std::string Counts(std::size_t done, std::size_t total, std::size_t failed) {
  std::string counts = std::to_string(done);
  counts += '/';
  counts += std::to_string(total);
  counts += " episodes, ";
  counts += std::to_string(failed);
  counts += " failed";
  return counts;
}

}  // namespace

Progress::Progress(std::ostream& out, bool terminal, std::size_t total, std::chrono::milliseconds interval)
    : out_(out), terminal_(terminal), total_(total), interval_(interval) {}

void Progress::Update(std::size_t done, std::size_t failed) {
  if (shown_ && done == shown_done_ && failed == shown_failed_) return;
  const auto now = std::chrono::steady_clock::now();
  if (shown_ && now - last_shown_ < interval_) return;
  Show(done, failed);
}

void Progress::Note(std::string_view line) {
  // "\r\033[K": back to the line's start and clear it, so the note does not mix with the bar.
  if (terminal_ && shown_) out_ << "\r\033[K";
  out_ << line << '\n';
  if (terminal_ && shown_) Show(shown_done_, shown_failed_);
  noted_since_shown_ = !terminal_;
  out_.flush();
}

void Progress::Finish(std::size_t done, std::size_t failed) {
  if (!shown_ || noted_since_shown_ || done != shown_done_ || failed != shown_failed_) Show(done, failed);
  if (terminal_) out_ << '\n';
  out_.flush();
}

void Progress::Show(std::size_t done, std::size_t failed) {
  if (terminal_) {
    const std::size_t filled = total_ == 0 ? kBarWidth : done * kBarWidth / total_;
    out_ << "\r\033[Kanalyze [" << std::string(filled, '#') << std::string(kBarWidth - filled, '.') << "] "
         << Counts(done, total_, failed);
  } else {
    out_ << "analyze: " << Counts(done, total_, failed) << '\n';
  }
  out_.flush();
  last_shown_ = std::chrono::steady_clock::now();
  shown_ = true;
  noted_since_shown_ = false;
  shown_done_ = done;
  shown_failed_ = failed;
}

}  // namespace simrip
