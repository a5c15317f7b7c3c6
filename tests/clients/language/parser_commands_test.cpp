// SimRip tests — the parser's commands: verbs and their synonyms, put's destinations, manner,
// verb-phrase sequences, before/after/instead of/together with, conditionals, self-corrections
// and politeness; and the inputs it must refuse, with the message it gives.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "tests/clients/language/parse_case.hpp"

namespace simrip::language::testing {
namespace {

class ParserCommands : public ::testing::TestWithParam<ParseCase> {};

TEST_P(ParserCommands, Parses) { ExpectParses(GetParam()); }

const ParseCase kCommands[] = {
    // Verbs.
    {"touch the red ball",
     {{"a0/verb", "touch"}, {"a0/object", "0"}, {"#a", "1"}, {"a0/manner", "normal"}}},
    {"tap the ball", {{"a0/verb", "touch"}}},
    {"pick up the red ball", {{"a0/verb", "pick_up"}, {"d0/colour", "red"}}},
    {"pick the red ball up", {{"a0/verb", "pick_up"}, {"d0/text", "the red ball"}}},
    {"pick it up", {{"a0/verb", "pick_up"}, {"d0/determiner", "it"}}},
    {"grab the ball", {{"a0/verb", "pick_up"}}},
    {"take the block", {{"a0/verb", "pick_up"}, {"d0/shape", "block"}}},
    {"grasp the ball", {{"a0/verb", "pick_up"}}},
    {"lift the ball", {{"a0/verb", "lift"}}},
    {"raise the red block", {{"a0/verb", "lift"}}},
    {"weigh the blue block", {{"a0/verb", "weigh"}, {"d0/colour", "blue"}}},
    {"look at the red ball", {{"a0/verb", "look_at"}}},
    {"point at the blue block", {{"a0/verb", "point_at"}}},
    {"point to it", {{"a0/verb", "point_at"}}},
    {"give me the red ball", {{"a0/verb", "give_me"}, {"d0/colour", "red"}}},
    {"hand me the ball", {{"a0/verb", "give_me"}}},
    {"bring me the block", {{"a0/verb", "give_me"}}},
    {"give it to me", {{"a0/verb", "give_me"}, {"a0/object", "0"}}},
    {"drop it", {{"a0/verb", "drop"}, {"a0/object", "0"}}},
    {"drop the ball", {{"a0/verb", "drop"}, {"d0/shape", "ball"}}},
    {"drop", {{"a0/verb", "drop"}, {"a0/object", "-1"}, {"#d", "0"}}},
    {"let go of the ball", {{"a0/verb", "drop"}}},
    {"release it", {{"a0/verb", "drop"}}},
    {"touch the red ball with the blue block",
     {{"a0/object", "0"}, {"a0/instrument", "1"}, {"d1/colour", "blue"}}},
    // Put and its destinations.
    {"put the red ball on the blue block",
     {{"a0/verb", "put"}, {"a0/put", "on"}, {"a0/object", "0"}, {"a0/destination", "[1]"}}},
    {"put the ball onto the block", {{"a0/put", "on"}}},
    {"put the ball on top of the block", {{"a0/put", "on"}}},
    {"put the red ball next to the blue block",
     {{"a0/put", "next_to"}, {"a0/destination", "[1]"}, {"#d", "2"}}},
    {"put the ball beside the block", {{"a0/put", "next_to"}}},
    {"place the ball behind the block", {{"a0/verb", "put"}, {"a0/put", "behind"}}},
    {"set the ball in front of the block", {{"a0/put", "in_front_of"}}},
    {"put the ball between the red block and the blue block",
     {{"a0/put", "between"}, {"a0/destination", "[1,2]"}}},
    {"move the ball away from the block", {{"a0/put", "away_from"}}},
    {"put the ball to the left of the block", {{"a0/put", "left_of"}}},
    {"put the ball to the right of the red block", {{"a0/put", "right_of"}, {"d1/colour", "red"}}},
    {"put the ball on the other side of the red block", {{"a0/put", "other_side_of"}, {"d1/colour", "red"}}},
    {"move the block to the other side of the ball", {{"a0/put", "other_side_of"}, {"d1/shape", "ball"}}},
    {"put the green block under the red block", {{"a0/put", "under"}, {"a0/destination", "[1]"}, {"d0/colour", "green"}}},
    {"put the block underneath the ball", {{"a0/put", "under"}}},
    {"place the block beneath the ball", {{"a0/put", "under"}}},
    {"put the ball on my left next to the block",
     {{"a0/put", "next_to"}, {"d0/spatial/0/relation", "left_of"}, {"a0/destination", "[1]"}}},
    {"put it down", {{"a0/verb", "put"}, {"a0/destination", "[]"}, {"a0/object", "0"}}},
    {"put the ball down", {{"a0/verb", "put"}, {"a0/destination", "[]"}, {"d0/shape", "ball"}}},
    {"put down the ball", {{"a0/destination", "[]"}}},
    // Manner.
    {"slowly touch the red ball", {{"a0/manner", "slowly"}}},
    {"touch the red ball slowly", {{"a0/manner", "slowly"}}},
    {"touch the red ball gently", {{"a0/manner", "slowly"}}},
    {"quickly pick up the block", {{"a0/manner", "quickly"}, {"a0/verb", "pick_up"}}},
    {"weigh the red ball fast", {{"a0/manner", "quickly"}}},
    {"put the ball very carefully on the block", {{"a0/manner", "slowly"}, {"a0/put", "on"}}},
    // Sequences.
    {"touch the red ball and pick up the blue block",
     {{"#a", "2"},
      {"a0/verb", "touch"},
      {"a0/object", "0"},
      {"a1/verb", "pick_up"},
      {"a1/object", "1"}}},
    {"touch the red ball, then pick up the blue block", {{"#a", "2"}, {"a1/verb", "pick_up"}}},
    {"touch the red ball and then the blue one",
     {{"#a", "2"}, {"a1/verb", "touch"}, {"a1/object", "1"}, {"d1/shape", "ball"}}},
    {"touch the red ball and then lift it", {{"a1/verb", "lift"}, {"a1/object", "0"}}},
    {"touch the ball, weigh the block and then slowly lift it",
     {{"#a", "3"}, {"a2/verb", "lift"}, {"a2/object", "1"}, {"a2/manner", "slowly"}}},
    {"before touching the red ball, weigh the blue block",
     {{"#a", "2"},
      {"a0/verb", "weigh"},
      {"a0/object", "1"},
      {"a1/verb", "touch"},
      {"a1/object", "0"}}},
    {"after touching the red ball, weigh the blue block",
     {{"a0/verb", "touch"}, {"a1/verb", "weigh"}}},
    {"touch the red ball before weighing the blue block",
     {{"a0/verb", "touch"}, {"a1/verb", "weigh"}}},
    {"touch the red ball after weighing the blue block",
     {{"a0/verb", "weigh"}, {"a0/object", "1"}, {"a1/verb", "touch"}, {"a1/object", "0"}}},
    {"before picking up the ball, look at it",
     {{"a0/verb", "look_at"}, {"a0/object", "0"}, {"a1/verb", "pick_up"}}},
    {"touch the ball before putting it on the block",
     {{"a1/verb", "put"}, {"a1/object", "0"}, {"a1/put", "on"}, {"a1/destination", "[1]"}}},
    {"after pointing at the block, drop the ball", {{"a0/verb", "point_at"}, {"a1/verb", "drop"}}},
    {"instead of the red ball, take the blue one",
     {{"#a", "1"},
      {"a0/verb", "pick_up"},
      {"a0/object", "1"},
      {"d1/colour", "blue"},
      {"d1/shape", "ball"}}},
    {"take the blue ball instead of the red one", {{"#a", "1"}, {"a0/object", "0"}, {"#d", "2"}}},
    {"together with the red ball, take the blue block",
     {{"a0/verb", "pick_up"}, {"a0/object", "2"}, {"d2/join", "and"}, {"d2/parts", "[1,0]"}}},
    {"take the blue block together with the red ball", {{"a0/object", "2"}, {"d2/parts", "[0,1]"}}},
    {"take the blue block along with the red ball", {{"d2/join", "and"}, {"d2/parts", "[0,1]"}}},
    // Conditionals.
    {"if there is a green ball, touch it",
     {{"c/description", "0"},
      {"c/negated", "false"},
      {"a0/object", "0"},
      {"d0/colour", "green"},
      {"d0/determiner", "a"},
      {"#d", "1"}}},
    {"if there's a green ball touch it", {{"c/description", "0"}, {"a0/object", "0"}}},
    {"if there is no green ball, touch the red one",
     {{"c/negated", "true"}, {"c/description", "0"}, {"a0/object", "1"}, {"d1/colour", "red"}}},
    {"if there are red blocks then weigh them",
     {{"d0/determiner", "all"}, {"a0/verb", "weigh"}, {"a0/object", "0"}}},
    {"touch the green ball if there is one",
     {{"c/description", "0"}, {"a0/object", "0"}, {"#d", "1"}}},
    // Declined: parsed, kept as said, never an action.
    {"don't touch the red ball", {{"#a", "0"}, {"declined", "[\"touch the red ball\"]"}}},
    {"do not touch the red ball, touch the blue one",
     {{"#a", "1"}, {"a0/object", "1"}, {"d1/colour", "blue"}, {"declined", "[\"touch the red ball\"]"}}},
    {"pick up the red block and don't drop it",
     {{"#a", "1"}, {"a0/verb", "pick_up"}, {"declined", "[\"drop it\"]"}}},
    // Self-corrections.
    {"pick up the red ball — no — the blue one",
     {{"corrected", "true"},
      {"#a", "1"},
      {"a0/object", "1"},
      {"d1/colour", "blue"},
      {"d1/shape", "ball"}}},
    {"pick up the red block, no, the blue one",
     {{"corrected", "true"}, {"a0/object", "1"}, {"d1/shape", "block"}}},
    {"pick up the red ball, I mean the blue one",
     {{"corrected", "true"}, {"a0/verb", "pick_up"}, {"a0/object", "1"}}},
    {"touch the red ball, sorry, the green ball",
     {{"corrected", "true"}, {"d1/colour", "green"}, {"a0/object", "1"}}},
    {"touch the red ball, no, wait, weigh it instead",
     {{"corrected", "true"}, {"#a", "1"}, {"a0/verb", "weigh"}, {"a0/object", "0"}}},
    {"touch the ball and lift the block, actually the red one",
     {{"corrected", "true"}, {"a0/object", "0"}, {"a1/object", "2"}, {"d2/shape", "block"}}},
    {"touch the red ball", {{"corrected", "false"}}},
    // Politeness.
    {"could you please touch the red ball, thanks",
     {{"a0/verb", "touch"}, {"d0/text", "the red ball"}}},
    {"I want you to pick up the block", {{"a0/verb", "pick_up"}}},
    {"hey robot, touch the red ball now", {{"a0/verb", "touch"}, {"#d", "1"}}},
    {"ok, can you weigh the blue block please", {{"a0/verb", "weigh"}}},
};

INSTANTIATE_TEST_SUITE_P(Utterances, ParserCommands, ::testing::ValuesIn(kCommands));

class ParserRefusals : public ::testing::TestWithParam<RefusalCase> {};

TEST_P(ParserRefusals, Refuses) { ExpectRefused(GetParam()); }

const RefusalCase kRefusals[] = {
    {"frobnicate the ball", "I don't know the word 'frobnicate'"},
    {"touch the frobnicator", "'frobnicator'"},
    {"", "I didn't hear anything"},
    {"   ", "I didn't hear anything"},
    {"please", "only heard politeness"},
    {"hey robot, thanks", "only heard politeness"},
    {"touch", "I expected an object after 'touch'"},
    {"pick up", "I expected an object after 'pick up'"},
    {"touch the", "I expected an object"},
    {"touch the ball between the red block", "I expected 'and'"},
    {"put the ball between the red block", "I expected 'and'"},
    {"put the ball", "I expected where to put 'the ball'"},
    {"pick the ball", "I expected 'up'"},
    {"the red ball", "I expected something to do"},
    {"touch the red ball the blue ball", "I didn't understand 'the'"},
    {"touch the ball that was", "I expected a place or a property after 'that was'"},
    {"touch the ball between me and you", "but not 'between me and you'"},
    {"touch the two biggest balls", "not 'the two biggest balls'"},
    {"don't touch the red ball, then the blue one", "I didn't understand ','"},
    {"touch 2.5 balls", "not '2.5'"},
    {"if there is a green ball", "I expected something to do"},
    {"if it is red, touch it", "I didn't understand 'it'"},
};

INSTANTIATE_TEST_SUITE_P(Inputs, ParserRefusals, ::testing::ValuesIn(kRefusals));

TEST(ParserRefusals, HostileLongInputIsRefusedQuickly) {
  std::string hostile;
  while (hostile.size() < 100 * 1024) {
    hostile += "touch the ball near the ball between the ball and ";
  }
  const auto started = std::chrono::steady_clock::now();
  const auto parsed = Parse(hostile);
  const auto took = std::chrono::steady_clock::now() - started;
  ASSERT_FALSE(parsed.has_value());
  EXPECT_NE(parsed.error().message.find("too long"), std::string::npos) << parsed.error().message;
  EXPECT_LT(took, std::chrono::milliseconds(50));
}

TEST(ParserRefusals, LongestAcceptedInputStillParses) {
  std::string text = "touch the ball";
  while (text.size() + 20 < kMaxUtteranceLength) text += " near the ball";
  const auto parsed = Parse(text);
  ASSERT_TRUE(parsed.has_value()) << parsed.error().message;
  EXPECT_EQ(parsed->actions.size(), 1u);
}

}  // namespace
}  // namespace simrip::language::testing
