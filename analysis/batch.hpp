// SimRip — a batch analysis: every query over every episode file, episodes spread over worker
// threads, answers handed on in file order whatever the number of workers.
#pragma once

#include <cstddef>
#include <functional>
#include <span>

#include "analysis/analysis_query.hpp"
#include "analysis/episode_answers.hpp"
#include "analysis/episode_files.hpp"
#include "analysis/progress.hpp"

namespace simrip {

struct BatchTally {
  std::size_t answered = 0;  //!< episodes with all their answers
  std::size_t failed = 0;    //!< episodes that did not open or failed under a query
  std::size_t passed_over = 0;  //!< files in folders that are no episodes
};

//! Answers `queries` over `files` on `jobs` threads (at least 1, at most one per file), each
//! opening the episodes it takes on its own. `deliver` hears each file's answers on the calling
//! thread, in the order of `files`; skipped and failed files are noted on `progress`, which is
//! updated as episodes finish.
BatchTally RunBatch(std::span<const EpisodeFile> files, std::span<const AnalysisQuery> queries, std::size_t jobs,
                    const std::function<void(const EpisodeAnswers&)>& deliver, Progress& progress);

}  // namespace simrip
