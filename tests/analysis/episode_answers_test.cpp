// SimRip tests — analysis/episode_answers: every answer is Handle's over the HTTP request the
// line stands for, and files that do not open are told apart.
#include "analysis/episode_answers.hpp"

#include <gtest/gtest.h>

#include "query/episode_queries.hpp"
#include "server/handler.hpp"
#include "tests/analysis/analysis_support.hpp"

namespace simrip {
namespace {

using analysis_testing::Library;
using analysis_testing::Queries;
using analysis_testing::TempFolder;
using analysis_testing::WriteFile;

//! What a client would send for each line of kMixedQueries, written out by hand.
std::vector<Request> HttpRequests() {
  return {
      {"GET", "/v1/objects/o1?t=1.5", "", "", ""},
      {"GET", "/v1/objects/o1/track?from=0&to=1&step=0.5", "", "", ""},
      {"GET", "/v1/relations?t=2&viewer=user&relation=left_of&ref=viewer", "", "", ""},
      {"GET", "/v1/events?type=collided", "", "", ""},
      {"GET", "/v1/world?t=latest", "", "", ""},
      {"POST", "/v1/simulate",
       R"({"t":1,"horizon":0.2,"changes":[{"action":"push","object":"o1","velocity":[0.3,0,0]}]})",
       "application/json", ""},
      {"GET", "/v1/objects/o99?t=1", "", "", ""},
  };
}

TEST(EpisodeAnswers, AreTheHandlersAnswersToTheHttpRequests) {
  const std::vector<AnalysisQuery> queries = Queries(analysis_testing::kMixedQueries);
  const std::vector<Request> requests = HttpRequests();
  ASSERT_EQ(queries.size(), requests.size());
  for (const char* name : {"b.db", "r.db", "g.db"}) {
    const std::filesystem::path path = Library() / name;
    const EpisodeAnswers answers = AnswerEpisode(EpisodeFile{path, true}, queries);
    ASSERT_EQ(answers.outcome, EpisodeAnswers::Outcome::kAnswered) << answers.note;
    EXPECT_TRUE(answers.note.empty());
    EXPECT_EQ(answers.file, path);
    auto episode = EpisodeQueries::Open(path);
    ASSERT_TRUE(episode.has_value());
    EXPECT_EQ(answers.episode, (*episode)->Status()->id);
    ASSERT_EQ(answers.answers.size(), requests.size());
    for (std::size_t i = 0; i < requests.size(); ++i) {
      const Response expected = Handle(requests[i], **episode);
      EXPECT_EQ(answers.answers[i].status, expected.status) << name << " query " << i;
      EXPECT_EQ(answers.answers[i].body.dump(), expected.body) << name << " query " << i;
    }
    EXPECT_EQ(answers.answers.back().status, 404) << "o99 is in no episode";
  }
}

TEST(EpisodeAnswers, TheTabletopAnswersRelationsOfItsUser) {
  const EpisodeAnswers answers = AnswerEpisode(EpisodeFile{Library() / "g.db", true}, Queries(analysis_testing::kMixedQueries));
  ASSERT_EQ(answers.answers.size(), 7u);
  EXPECT_EQ(answers.answers[2].status, 200);
  EXPECT_EQ(answers.answers[2].body["viewer"], "user");
}

TEST(EpisodeAnswers, PassesOverANonEpisodeInAFolderAndFailsOneNamed) {
  TempFolder folder("simrip-episode-answers");
  const auto notes = folder.path() / "notes.txt";
  WriteFile(notes, "not an episode");
  const auto queries = Queries(R"({"query":"world"})");
  const EpisodeAnswers found = AnswerEpisode(EpisodeFile{notes, true}, queries);
  EXPECT_EQ(found.outcome, EpisodeAnswers::Outcome::kNotAnEpisode);
  EXPECT_TRUE(found.answers.empty());
  EXPECT_TRUE(found.note.starts_with("skipped " + notes.string() + ": ")) << found.note;
  const EpisodeAnswers named = AnswerEpisode(EpisodeFile{notes, false}, queries);
  EXPECT_EQ(named.outcome, EpisodeAnswers::Outcome::kFailed);
  EXPECT_EQ(named.note, found.note);
}

TEST(EpisodeAnswers, FailsACorruptFile) {
  TempFolder folder("simrip-episode-answers");
  const auto corrupt = folder.path() / "cut.db";
  WriteFile(corrupt, analysis_testing::FileBytes(Library() / "b.db").substr(0, 3000));
  const EpisodeAnswers answers = AnswerEpisode(EpisodeFile{corrupt, true}, Queries(R"({"query":"world"})"));
  EXPECT_EQ(answers.outcome, EpisodeAnswers::Outcome::kFailed);
  EXPECT_TRUE(answers.answers.empty());
  EXPECT_TRUE(answers.note.starts_with("skipped " + corrupt.string() + ": ")) << answers.note;
}

}  // namespace
}  // namespace simrip
