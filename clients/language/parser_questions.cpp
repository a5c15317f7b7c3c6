// SimRip — the grammar's rules for questions: where, what, which, how, is there, and yes/no
// questions about an object (parser_grammar.hpp).
#include "clients/language/parser_grammar.hpp"

namespace simrip::language::parsing {

bool Parser::AcceptBe() {
  if (AcceptAny({"was", "were"})) {
    tense_ = TimeKind::kPast;
    return true;
  }
  return AcceptAny({"is", "are"});
}

int Parser::ParseSubject(std::string_view after, Determiner bare) {
  NounOptions options;
  options.bare = bare;
  in_question_subject_ = true;
  const int subject = ParseObject(after, options);
  in_question_subject_ = false;
  antecedent_ = subject;
  return subject;
}

void Parser::ParseQuestion() {
  const std::size_t start = pos_;
  Question question;
  if (Accept("where")) {
    if (Accept("will")) {
      question.kind = QuestionKind::kWhereWillBe;
      question.subject = ParseSubject("where will");
      if (!Accept("be")) FailHere();
      const std::optional<TimeRef> time = TryParseTime();
      if (!time || time->kind != TimeKind::kFuture) {
        Fail("I expected how far ahead after 'be', such as 'in 2 seconds'");
      }
      question.time = *time;
      utterance_.question = question;
      return;
    }
    if (!AcceptBe()) FailHere();
    question.kind = QuestionKind::kWhere;
    question.subject = ParseSubject(Said(start));
  } else if (Accept("what")) {
    ParseWhat(question, start);
  } else if (Accept("which")) {
    ParseWhich(question, start);
  } else if (Accept("how")) {
    ParseHow(question, start);
  } else if (AcceptAny({"was there", "were there", "did you see"})) {
    tense_ = TimeKind::kPast;
    ParseIsThere(question, start);
  } else if (AcceptAny({"is there", "are there", "do you see", "can you see"})) {
    ParseIsThere(question, start);
  } else if (AcceptBe()) {
    ParseIsIt(question, start);
  } else {
    FailHere();
  }
  question.time = TryParseTime().value_or(
      TimeRef{.kind = tense_, .seconds = 0.0, .event = {}, .event_object = -1});
  if (question.time.kind != TimeKind::kNow) {
    for (const auto& [description, clause] : untensed_) {
      Desc(description).spatial[clause].time = question.time;
    }
  }
  utterance_.question = question;
}

void Parser::ParseIsThere(Question& question, std::size_t start) {
  question.kind = QuestionKind::kIsThere;
  question.subject = ParseSubject(Said(start), Determiner::kA);
}

void Parser::ParseWhat(Question& question, std::size_t start) {
  if (AcceptAny({"colour", "color", "shape"})) {
    question.kind =
        tokens_[pos_ - 1].text == "shape" ? QuestionKind::kWhatShape : QuestionKind::kWhatColour;
    if (!AcceptBe()) FailHere();
    question.subject = ParseSubject(Said(start));
  } else if (AcceptAny({"did", "does", "do"})) {
    if (tokens_[pos_ - 1].text == "did") tense_ = TimeKind::kPast;
    if (Accept("i")) {
      if (!AcceptAny({"move", "push"})) FailHere();
      question.kind = QuestionKind::kWhatMoved;
    } else if (Accept("you")) {
      if (AcceptAny({"touch", "tap"})) {
        question.kind = QuestionKind::kWhatTouched;
      } else if (Accept("weigh")) {
        question.kind = QuestionKind::kWhatWeighed;
      } else if (AcceptAny({"put down", "drop", "release", "let go of"})) {
        question.kind = QuestionKind::kWhatReleased;
      } else if (AcceptAny({"hold", "pick up", "grab", "lift", "carry"})) {
        question.kind = QuestionKind::kWhatHolding;
      } else {
        FailHere();
      }
    } else {
      question.kind = QuestionKind::kHowHeavy;
      question.subject = ParseSubject(Said(start));
      if (!Accept("weigh")) FailHere();
    }
  } else if (!AcceptBe()) {
    FailHere();
  } else if (Accept("you")) {
    if (!AcceptAny({"holding", "carrying", "grasping"})) FailHere();
    question.kind = QuestionKind::kWhatHolding;
  } else if (AcceptAny({"in your hand", "in your gripper"})) {
    question.kind = QuestionKind::kWhatHolding;
  } else if (Accept("the weight of")) {
    question.kind = QuestionKind::kHowHeavy;
    question.subject = ParseSubject(Said(start));
  } else {
    if (!MatchSpatial(Rest())) {
      Fail(Concat({"I expected a place after ", Quoted(Said(start)),
                   ", such as 'on my left' or 'near the red ball'"}));
    }
    question.kind = QuestionKind::kWhat;
    Description what;  // whatever is there: the answer lists every match
    what.determiner = Determiner::kAll;
    what.spatial.push_back(ParseSpatial());
    what.text = Said(start);
    question.subject = Add(std::move(what));
    untensed_.emplace_back(question.subject, 0);
  }
}

// "which ball is on my left", "which of the blocks was the heaviest", "which balls are red":
// the words after "is" narrow the subject, which takes every match unless they rank it.
void Parser::ParseWhich(Question& question, std::size_t start) {
  question.kind = QuestionKind::kWhich;
  Accept("of");
  question.subject = ParseSubject(Said(start), Determiner::kAll);
  if (!AcceptBe()) Fail(Concat({"I expected 'is' or 'was' after ", Quoted(Said(start))}));
  // A copy: the clauses parsed here add descriptions, which may move the subject's.
  Description subject = Desc(question.subject);
  const std::size_t predicate = pos_;
  const bool placed = ParsePredicate(subject, start);
  Desc(question.subject) = std::move(subject);
  if (placed) untensed_.emplace_back(question.subject, Desc(question.subject).spatial.size() - 1);
  question.predicate = Said(predicate);
}

// "is the blue ball on my left", "was the red block heavy", "is it the biggest": the subject
// as said, and a test: what the predicate picks out among everything the subject's words fit
// ("the blue balls on my left"), or for a ranking among the things of its kind ("the
// heaviest block").
void Parser::ParseIsIt(Question& question, std::size_t start) {
  // The subject's noun phrase would take "on my left" in "is the blue ball on my left" as its
  // own: it ends at the last word that leaves a whole predicate (and a time) after it.
  for (std::size_t end = tokens_.size() - 1; end > pos_; --end) {
    Parser trial = *this;
    Question attempt = question;
    if (trial.TryIsIt(attempt, start, end)) {
      *this = std::move(trial);
      question = std::move(attempt);
      return;
    }
  }
  ParseIsItUpTo(question, start, tokens_.size());  // no split fits: fail with this reading's reason
}

bool Parser::TryIsIt(Question& question, std::size_t start, std::size_t subject_end) {
  try {
    ParseIsItUpTo(question, start, subject_end);
  } catch (const Failure&) {
    return false;
  }
  const std::size_t here = pos_;
  TryParseTime();
  const bool whole = AtEnd();
  pos_ = here;
  return whole;
}

void Parser::ParseIsItUpTo(Question& question, std::size_t start, std::size_t subject_end) {
  question.kind = QuestionKind::kIsIt;
  std::vector<Token> all = tokens_;
  tokens_.resize(subject_end);
  question.subject = ParseSubject(Said(start));
  if (!AtEnd()) Fail(Concat({"I expected a place or a property after ", Quoted(Said(start))}));
  tokens_ = std::move(all);
  const std::size_t predicate = pos_;
  Description asked;
  asked.determiner = Determiner::kAll;
  const bool placed = ParsePredicate(asked, start);
  question.predicate = Said(predicate);

  const Description& subject = Desc(question.subject);
  const bool plain = subject.determiner != Determiner::kIt && subject.join == Description::Join::kNone;
  const bool ranked = asked.superlative || asked.ordinal;
  Description test = plain && !ranked ? subject : Description{};
  test.shape = plain ? subject.shape : Shape::kAny;
  test.determiner = asked.determiner;
  test.ordinal = asked.ordinal;
  test.superlative = asked.superlative;
  test.superlative_ref = asked.superlative_ref;
  if (asked.colour) test.colour = asked.colour;
  if (asked.size) test.size = asked.size;
  if (asked.weight) test.weight = asked.weight;
  for (SpatialClause& clause : asked.spatial) test.spatial.push_back(std::move(clause));
  test.text = Said(start);
  std::vector<std::size_t> untensed;  // the copied clauses take the question's time, as the subject's do
  for (const auto& [description, clause] : untensed_) {
    if (description == question.subject && plain && !ranked) untensed.push_back(clause);
  }
  if (placed) untensed.push_back(test.spatial.size() - 1);
  question.test = Add(std::move(test));
  for (std::size_t clause : untensed) untensed_.emplace_back(question.test, clause);
}

// What a which or yes/no question or a relative clause says of its subject: a place ("on my
// left", "left of the red ball") or properties ("red", "heavy", "the biggest", "closest to
// me"), added to `description`; true when it was a place.
bool Parser::ParsePredicate(Description& description, std::size_t start) {
  if (MatchSpatial(Rest())) {
    description.spatial.push_back(ParseSpatial());
    return true;
  }
  Accept("the");
  bool modified = false;
  while (ParsePremodifier(description)) modified = true;
  if (!modified) {
    Fail(Concat({"I expected a place or a property after ", Quoted(Said(start)),
                 ", such as 'on my left' or 'the heaviest'"}));
  }
  Accept("one");
  if (description.superlative || description.ordinal) description.determiner = Determiner::kThe;
  ParseSuperlativeReference(description);
  DefaultDistanceReference(description);
  return false;
}

void Parser::ParseHow(Question& question, std::size_t start) {
  question.kind = QuestionKind::kHowHeavy;
  if (Accept("heavy")) {
    if (!AcceptBe()) FailHere();
    question.subject = ParseSubject(Said(start));
  } else if (Accept("much")) {
    if (Accept("did")) {
      tense_ = TimeKind::kPast;
    } else if (!AcceptAny({"does", "do"})) {
      FailHere();
    }
    question.subject = ParseSubject(Said(start));
    if (!Accept("weigh")) FailHere();
  } else if (Accept("many")) {
    question.kind = QuestionKind::kHowMany;
    const std::size_t subject_start = pos_;
    question.subject = ParseSubject(Said(start));
    Desc(question.subject).determiner = Determiner::kAll;
    if (AcceptBe()) {
      Accept("there");
      if (MatchSpatial(Rest())) {
        SpatialClause clause = ParseSpatial();  // first: its references may move the subject
        Desc(question.subject).spatial.push_back(std::move(clause));
        untensed_.emplace_back(question.subject, Desc(question.subject).spatial.size() - 1);
        Desc(question.subject).text = Said(subject_start);  // "balls are on my left"
      }
    } else if (AcceptAny({"did you see", "were there"})) {
      tense_ = TimeKind::kPast;
    } else {
      AcceptAny({"do you see", "can you see"});
    }
  } else {
    FailHere();
  }
}

}  // namespace simrip::language::parsing
