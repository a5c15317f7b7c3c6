// SimRip — answering a batch's queries over one episode file.
#include "analysis/episode_answers.hpp"

#include <exception>

#include "query/episode_queries.hpp"
#include "server/handler.hpp"

namespace simrip {
namespace {

EpisodeAnswers Failed(const EpisodeFile& file, std::string note, EpisodeAnswers::Outcome outcome) {
  EpisodeAnswers failed;
  failed.file = file.path;
  failed.outcome = outcome;
  failed.note = std::move(note);
  return failed;
}

//! "failed FILE: query N (line L): message" for the first query the file failed under.
std::string QueryFailure(const EpisodeFile& file, const AnalysisQuery& query, std::size_t index,
                         const QueryAnswer& answer) {
  std::string note = "failed ";
  note += file.path.string();
  note += ": query ";
  note += std::to_string(index);
  note += " (line ";
  note += std::to_string(query.line);
  note += "): ";
  const auto error = answer.body.find("error");
  if (error != answer.body.end() && error->contains("message") && error->at("message").is_string()) {
    note += error->at("message").get<std::string>();
  } else {
    note += "status ";
    note += std::to_string(answer.status);
  }
  return note;
}

EpisodeAnswers Answer(const EpisodeFile& file, std::span<const AnalysisQuery> queries) {
  auto opened = EpisodeQueries::Open(file.path);
  if (!opened) {
    // A StoreError's message starts with the file's name.
    std::string note = "skipped ";
    note += opened.error().message;
    const bool passed_over = file.from_folder && opened.error().code == StoreError::Code::kNotAnEpisode;
    return Failed(file, std::move(note),
                  passed_over ? EpisodeAnswers::Outcome::kNotAnEpisode : EpisodeAnswers::Outcome::kFailed);
  }
  const EpisodeQueries& episode = **opened;
  const QueryResult<EpisodeStatus> status = episode.Status();
  if (!status) {
    std::string note = "skipped ";
    note += file.path.string();
    note += ": ";
    note += status.error().message;
    return Failed(file, std::move(note), EpisodeAnswers::Outcome::kFailed);
  }
  EpisodeAnswers answers;
  answers.file = file.path;
  answers.episode = status->id;
  answers.answers.reserve(queries.size());
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const Response response = Handle(queries[i].request, episode);
    QueryAnswer answer{response.status, nlohmann::ordered_json::parse(response.body, nullptr, false)};
    // Every endpoint a query reaches answers JSON; a body that is not would still be kept whole.
    if (answer.body.is_discarded()) answer.body = response.body;
    if (response.status >= 500 && answers.outcome == EpisodeAnswers::Outcome::kAnswered) {
      answers.outcome = EpisodeAnswers::Outcome::kFailed;
      answers.note = QueryFailure(file, queries[i], i, answer);
    }
    answers.answers.push_back(std::move(answer));
  }
  return answers;
}

}  // namespace

EpisodeAnswers AnswerEpisode(const EpisodeFile& file, std::span<const AnalysisQuery> queries) {
  try {
    return Answer(file, queries);
  } catch (const std::exception& failure) {
    std::string note = "skipped ";
    note += file.path.string();
    note += ": ";
    note += failure.what();
    return Failed(file, std::move(note), EpisodeAnswers::Outcome::kFailed);
  }
}

}  // namespace simrip
