// SimRip tests — analysis/progress: plain lines off a terminal, throttled; the bar on one.
#include "analysis/progress.hpp"

#include <sstream>

#include <gtest/gtest.h>

namespace simrip {
namespace {

using std::chrono::milliseconds;

TEST(Progress, WritesPlainLinesWhenNotATerminal) {
  std::ostringstream out;
  Progress progress(out, false, 3, milliseconds(0));
  progress.Update(0, 0);
  progress.Update(1, 0);
  progress.Update(1, 0);
  progress.Note("skipped x.db: not an episode");
  progress.Update(2, 1);
  progress.Finish(3, 1);
  EXPECT_EQ(out.str(),
            "analyze: 0/3 episodes, 0 failed\n"
            "analyze: 1/3 episodes, 0 failed\n"
            "skipped x.db: not an episode\n"
            "analyze: 2/3 episodes, 1 failed\n"
            "analyze: 3/3 episodes, 1 failed\n");
}

TEST(Progress, ShowsAtMostAFewUpdatesASecondButAlwaysTheLast) {
  std::ostringstream out;
  Progress progress(out, false, 50, milliseconds(3'600'000));
  for (std::size_t done = 0; done <= 49; ++done) progress.Update(done, 0);
  progress.Finish(50, 2);
  EXPECT_EQ(out.str(), "analyze: 0/50 episodes, 0 failed\nanalyze: 50/50 episodes, 2 failed\n");
}

TEST(Progress, EndsWithTheStateAfterTheLastNote) {
  std::ostringstream out;
  Progress progress(out, false, 2, milliseconds(0));
  progress.Update(2, 1);
  progress.Note("skipped x.db: not an episode");
  progress.Finish(2, 1);
  EXPECT_EQ(out.str(),
            "analyze: 2/2 episodes, 1 failed\n"
            "skipped x.db: not an episode\n"
            "analyze: 2/2 episodes, 1 failed\n");
}

TEST(Progress, RedrawsABarInPlaceOnATerminal) {
  std::ostringstream out;
  Progress progress(out, true, 4, milliseconds(0));
  progress.Update(1, 0);
  progress.Note("skipped x.db: not an episode");
  progress.Finish(4, 1);
  const std::string quarter = "\r\033[Kanalyze [#######.......................] 1/4 episodes, 0 failed";
  EXPECT_EQ(out.str(), quarter + "\r\033[Kskipped x.db: not an episode\n" + quarter +
                           "\r\033[Kanalyze [##############################] 4/4 episodes, 1 failed\n");
}

}  // namespace
}  // namespace simrip
