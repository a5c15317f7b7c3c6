// SimRip — running a batch on worker threads and delivering its answers in order.
#include "analysis/batch.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace simrip {
namespace {

// How often the delivering thread wakes to redraw progress while it waits for the next file.
constexpr std::chrono::milliseconds kProgressTick(100);

//! The finished files' answers, kept until their turn to be delivered comes.
struct Finished {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<std::optional<EpisodeAnswers>> slots;
  std::size_t done = 0;
  std::size_t failed = 0;
};

}  // namespace

BatchTally RunBatch(std::span<const EpisodeFile> files, std::span<const AnalysisQuery> queries, std::size_t jobs,
                    const std::function<void(const EpisodeAnswers&)>& deliver, Progress& progress) {
  Finished finished;
  finished.slots.resize(files.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < files.size(); i = next++) {
      EpisodeAnswers answers = AnswerEpisode(files[i], queries);
      const std::lock_guard lock(finished.mutex);
      finished.done += 1;
      if (answers.outcome == EpisodeAnswers::Outcome::kFailed) finished.failed += 1;
      finished.slots[i] = std::move(answers);
      finished.changed.notify_one();
    }
  };
  std::vector<std::jthread> workers;
  const std::size_t threads = std::clamp<std::size_t>(jobs, 1, std::max<std::size_t>(files.size(), 1));
  for (std::size_t i = 0; i < threads; ++i) workers.emplace_back(work);

  BatchTally tally;
  for (std::size_t i = 0; i < files.size(); ++i) {
    EpisodeAnswers answers;
    {
      std::unique_lock lock(finished.mutex);
      while (!finished.slots[i]) {
        progress.Update(finished.done, finished.failed);
        finished.changed.wait_for(lock, kProgressTick);
      }
      answers = std::move(*finished.slots[i]);
      finished.slots[i].reset();
      progress.Update(finished.done, finished.failed);
    }
    switch (answers.outcome) {
      case EpisodeAnswers::Outcome::kAnswered: tally.answered += 1; break;
      case EpisodeAnswers::Outcome::kNotAnEpisode: tally.passed_over += 1; break;
      case EpisodeAnswers::Outcome::kFailed: tally.failed += 1; break;
    }
    if (!answers.note.empty()) progress.Note(answers.note);
    deliver(answers);
  }
  progress.Finish(files.size(), tally.failed);
  return tally;
}

}  // namespace simrip
