// SimRip tests — the parser's questions: each question kind, its subject, and its time (kNow
// for the present, kPast for "was"/"were"/"did" without a time, or the time phrase said).
#include <gtest/gtest.h>

#include "tests/clients/language/parse_case.hpp"

namespace simrip::language::testing {
namespace {

class ParserQuestions : public ::testing::TestWithParam<ParseCase> {};

TEST_P(ParserQuestions, Parses) { ExpectParses(GetParam()); }

const ParseCase kQuestions[] = {
    // Where.
    {"where is the red ball",
     {{"q/kind", "where"},
      {"q/subject", "0"},
      {"q/time/kind", "now"},
      {"d0/colour", "red"},
      {"#a", "0"}}},
    {"where's the red ball?", {{"q/kind", "where"}, {"d0/shape", "ball"}}},
    {"where was the red ball", {{"q/time/kind", "past"}}},
    {"where was the red ball 5 seconds ago", {{"q/time/kind", "ago"}, {"q/time/seconds", "5"}}},
    {"where was the ball a second ago", {{"q/time/kind", "ago"}, {"q/time/seconds", "1"}}},
    {"where was the ball two seconds ago", {{"q/time/kind", "ago"}, {"q/time/seconds", "2"}}},
    {"where was the ball 2.5 s ago", {{"q/time/seconds", "2.5"}}},
    {"where was the ball a minute ago", {{"q/time/seconds", "60"}}},
    {"where was the ball at the start", {{"q/time/kind", "start"}}},
    {"where was the ball at the beginning", {{"q/time/kind", "start"}}},
    {"where was the ball at 12 seconds", {{"q/time/kind", "at"}, {"q/time/seconds", "12"}}},
    {"where was the ball at t=12", {{"q/time/kind", "at"}, {"q/time/seconds", "12"}}},
    {"where was the ball at time 12", {{"q/time/kind", "at"}, {"q/time/seconds", "12"}}},
    {"where was the red ball before you touched it",
     {{"q/time/kind", "before_event"}, {"q/time/event", "touched"}, {"q/time/event_object", "0"}}},
    {"where was the red ball after you picked it up",
     {{"q/time/kind", "after_event"}, {"q/time/event", "grasped"}, {"q/time/event_object", "0"}}},
    {"where was the ball before I moved it",
     {{"q/time/event", "user_moved"}, {"q/time/event_object", "0"}}},
    {"where was the ball after you touched the red block",
     {{"q/time/event_object", "1"}, {"d1/colour", "red"}, {"q/subject", "0"}}},
    {"where is it", {{"q/kind", "where"}, {"d0/determiner", "it"}}},
    {"where was the ball on my left at the start",
     {{"q/time/kind", "start"},
      {"d0/spatial/0/relation", "left_of"},
      {"d0/spatial/0/time/kind", "start"}}},
    {"where was the ball that was on my left",
     {{"q/time/kind", "past"}, {"d0/spatial/0/time/kind", "past"}}},
    {"where is the ball that you were holding",
     {{"d0/history/0/kind", "held_by_robot"}, {"q/time/kind", "now"}}},
    // Where will.
    {"where will the red ball be in 2 seconds",
     {{"q/kind", "where_will_be"},
      {"q/time/kind", "future"},
      {"q/time/seconds", "2"},
      {"d0/colour", "red"}}},
    {"where will the block be in three seconds", {{"q/time/seconds", "3"}}},
    // What is there.
    {"what is on my left",
     {{"q/kind", "what"},
      {"q/subject", "0"},
      {"d0/shape", "any"},
      {"d0/determiner", "all"},
      {"d0/spatial/0/relation", "left_of"},
      {"d0/spatial/0/viewer", "speaker"},
      {"q/time/kind", "now"}}},
    {"what's on your right", {{"q/kind", "what"}, {"d0/spatial/0/viewer", "robot"}}},
    {"what was on your right at the start",
     {{"q/time/kind", "start"},
      {"d0/spatial/0/relation", "right_of"},
      {"d0/spatial/0/time/kind", "start"}}},
    {"what was on my left", {{"q/time/kind", "past"}, {"d0/spatial/0/time/kind", "past"}}},
    {"what is near the red ball",
     {{"q/subject", "1"}, {"d1/spatial/0/relation", "near"}, {"d1/spatial/0/refs", "[0]"}}},
    {"what is between the red ball and the blue block",
     {{"q/subject", "2"}, {"d2/spatial/0/relation", "between"}, {"d2/spatial/0/refs", "[0,1]"}}},
    {"what is in front of you",
     {{"d0/spatial/0/relation", "in_front_of"}, {"d0/spatial/0/body", "robot"}}},
    {"what is behind the block from your view", {{"d1/spatial/0/viewer", "robot"}}},
    // Colour, shape, weight.
    {"what colour is the ball on my left",
     {{"q/kind", "what_colour"}, {"d0/spatial/0/relation", "left_of"}, {"d0/shape", "ball"}}},
    {"what color was the block at the beginning",
     {{"q/kind", "what_colour"}, {"q/time/kind", "start"}}},
    {"what colour is it", {{"q/kind", "what_colour"}, {"d0/determiner", "it"}}},
    {"what shape is the biggest one", {{"q/kind", "what_shape"}, {"d0/superlative", "biggest"}}},
    {"how heavy is the red block", {{"q/kind", "how_heavy"}, {"d0/colour", "red"}}},
    {"how heavy was the ball at the start", {{"q/kind", "how_heavy"}, {"q/time/kind", "start"}}},
    {"what does the red block weigh",
     {{"q/kind", "how_heavy"}, {"d0/shape", "block"}, {"q/time/kind", "now"}}},
    {"how much does the blue ball weigh", {{"q/kind", "how_heavy"}, {"d0/colour", "blue"}}},
    {"what is the weight of the green ball", {{"q/kind", "how_heavy"}, {"d0/colour", "green"}}},
    // How many.
    {"how many balls are there",
     {{"q/kind", "how_many"},
      {"d0/shape", "ball"},
      {"d0/determiner", "all"},
      {"q/time/kind", "now"}}},
    {"how many blue blocks were there at the start",
     {{"q/kind", "how_many"},
      {"d0/colour", "blue"},
      {"d0/shape", "block"},
      {"q/time/kind", "start"}}},
    {"how many blocks were there", {{"q/time/kind", "past"}}},
    {"how many balls are on my left",
     {{"d0/spatial/0/relation", "left_of"}, {"d0/text", "balls are on my left"}}},
    {"how many balls are left of the big red block near the green ball",
     {{"d0/spatial/0/refs", "[2]"}, {"d2/colour", "red"}, {"d2/spatial/0/refs", "[1]"}, {"d1/colour", "green"}}},
    // Holding, moved, touched.
    {"what are you holding",
     {{"q/kind", "what_holding"}, {"q/time/kind", "now"}, {"q/subject", "-1"}}},
    {"what were you holding 3 seconds ago",
     {{"q/kind", "what_holding"}, {"q/time/kind", "ago"}, {"q/time/seconds", "3"}}},
    {"what were you holding at the start", {{"q/kind", "what_holding"}, {"q/time/kind", "start"}}},
    {"what were you holding", {{"q/time/kind", "past"}}},
    {"what did I move", {{"q/kind", "what_moved"}, {"q/time/kind", "past"}}},
    {"what did I move 10 seconds ago", {{"q/kind", "what_moved"}, {"q/time/kind", "ago"}}},
    {"what did you touch", {{"q/kind", "what_touched"}, {"q/time/kind", "past"}}},
    {"what did you touch at the start", {{"q/kind", "what_touched"}, {"q/time/kind", "start"}}},
    {"what did you weigh", {{"q/kind", "what_weighed"}, {"q/time/kind", "past"}, {"q/subject", "-1"}}},
    {"what did you weigh 5 seconds ago", {{"q/kind", "what_weighed"}, {"q/time/kind", "ago"}}},
    {"what did you put down", {{"q/kind", "what_released"}, {"q/time/kind", "past"}}},
    {"what did you drop at the start", {{"q/kind", "what_released"}, {"q/time/kind", "start"}}},
    // Which.
    {"which ball is on my left",
     {{"q/kind", "which"},
      {"q/predicate", "on my left"},
      {"d0/determiner", "all"},
      {"d0/shape", "ball"},
      {"d0/spatial/0/relation", "left_of"},
      {"d0/spatial/0/time/kind", "now"}}},
    {"which blocks were left of the red ball at the start",
     {{"q/time/kind", "start"},
      {"d0/spatial/0/refs", "[1]"},
      {"d0/spatial/0/time/kind", "start"},
      {"d1/colour", "red"}}},
    {"which block is the heaviest",
     {{"q/predicate", "the heaviest"}, {"d0/superlative", "heaviest"}, {"d0/determiner", "the"}}},
    {"which of the balls is red", {{"d0/colour", "red"}, {"d0/determiner", "all"}, {"q/predicate", "red"}}},
    {"which blue block is heavy", {{"d0/colour", "blue"}, {"d0/weight", "heavy"}, {"d0/determiner", "all"}}},
    {"which one is closest to me",
     {{"d0/superlative", "nearest"}, {"d0/superlative_ref/body", "speaker"}, {"q/predicate", "closest to me"}}},
    {"which ball is the closest one",
     {{"d0/superlative", "nearest"}, {"d0/superlative_ref/relation", "closest_to"}}},
    {"which ball is closest to the red block", {{"d0/superlative_ref/refs", "[1]"}, {"d1/colour", "red"}}},
    // Is it so.
    {"is the blue ball on my left",
     {{"q/kind", "is_it"},
      {"q/subject", "0"},
      {"q/test", "1"},
      {"q/predicate", "on my left"},
      {"d0/determiner", "the"},
      {"d1/determiner", "all"},
      {"d1/colour", "blue"},
      {"d1/shape", "ball"},
      {"d1/spatial/0/relation", "left_of"}}},
    {"was the ball on my left red at the start",
     {{"q/time/kind", "start"},
      {"d0/spatial/0/time/kind", "start"},
      {"d1/spatial/0/time/kind", "start"},
      {"d1/colour", "red"},
      {"q/predicate", "red"}}},
    {"is the red block heavy", {{"q/kind", "is_it"}, {"d1/weight", "heavy"}, {"d1/colour", "red"}}},
    {"is the red ball blue", {{"d0/colour", "red"}, {"d1/colour", "blue"}}},
    {"is the red block the heaviest",
     {{"d1/superlative", "heaviest"}, {"d1/shape", "block"}, {"d1/colour", "null"}, {"d1/determiner", "the"}}},
    {"is it near the green ball",
     {{"d0/determiner", "it"}, {"d2/shape", "any"}, {"d2/spatial/0/relation", "near"}, {"d2/spatial/0/refs", "[1]"}}},
    {"are the balls closest to me", {{"d0/determiner", "all"}, {"d1/superlative", "nearest"}}},
    {"was the block left of the red ball 5 seconds ago",
     {{"q/time/kind", "ago"}, {"d2/spatial/0/time/kind", "ago"}, {"d2/spatial/0/refs", "[1]"}}},
    // Is there.
    {"is there a green ball",
     {{"q/kind", "is_there"},
      {"d0/determiner", "a"},
      {"d0/colour", "green"},
      {"q/time/kind", "now"}}},
    {"is there a ball on my left", {{"q/kind", "is_there"}, {"d0/spatial/0/relation", "left_of"}}},
    {"are there any red blocks",
     {{"q/kind", "is_there"}, {"d0/determiner", "all"}, {"d0/shape", "block"}}},
    {"was there a blue ball at the start", {{"q/kind", "is_there"}, {"q/time/kind", "start"}}},
    {"is there a ball near the red block 5 seconds ago",
     {{"q/time/kind", "ago"}, {"d1/spatial/0/time/kind", "ago"}, {"d1/spatial/0/refs", "[0]"}}},
    {"can you see a red ball", {{"q/kind", "is_there"}, {"d0/colour", "red"}}},
    {"robot, is there a yellow block please", {{"q/kind", "is_there"}, {"d0/colour", "yellow"}}},
};

INSTANTIATE_TEST_SUITE_P(Utterances, ParserQuestions, ::testing::ValuesIn(kQuestions));

TEST(ParserQuestions, KeepsTheUtteranceAsTyped) {
  const auto parsed = Parse("Where is the RED ball?");
  ASSERT_TRUE(parsed.has_value()) << parsed.error().message;
  EXPECT_EQ(parsed->text, "Where is the RED ball?");
  EXPECT_EQ(parsed->descriptions.at(0).text, "the red ball");
}

TEST(ParserQuestions, UnfinishedQuestionsAreRefused) {
  for (const char* text :
       {"where is", "where will the ball be", "what colour", "how many", "what is", "which ball",
        "which ball is", "which ball is touch", "which is on my left", "is the ball", "is the ball the",
        "is touch the ball"}) {
    EXPECT_FALSE(Parse(text).has_value()) << text;
  }
}

}  // namespace
}  // namespace simrip::language::testing
