// SimRip tests — the tokenizer: words lowercased, numbers valued, contractions spelled out,
// and the punctuation the grammar uses (commas, dashes, "=") kept as tokens.
#include "clients/language/tokenizer.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace simrip::language {
namespace {

std::vector<std::string> Words(std::string_view text) {
  std::vector<std::string> words;
  for (const Token& token : Tokenize(text)) words.push_back(token.text);
  return words;
}

using WordList = std::vector<std::string>;

TEST(Tokenizer, LowercasesAndSplitsOnSpaces) {
  EXPECT_EQ(Words("Touch  the RED\tball"), (WordList{"touch", "the", "red", "ball"}));
}

TEST(Tokenizer, EmptyAndBlankGiveNoTokens) {
  EXPECT_TRUE(Tokenize("").empty());
  EXPECT_TRUE(Tokenize("  \t ?! ").empty());
}

TEST(Tokenizer, NumbersCarryTheirValue) {
  const std::vector<Token> tokens = Tokenize("5 2.5 twelve one ball");
  ASSERT_EQ(tokens.size(), 5u);
  EXPECT_EQ(tokens[0].number, 5.0);
  EXPECT_EQ(tokens[1].text, "2.5");
  EXPECT_EQ(tokens[1].number, 2.5);
  EXPECT_EQ(tokens[2].number, 12.0);
  EXPECT_EQ(tokens[3].text, "one");  // kept as a word too: "the red one"
  EXPECT_EQ(tokens[3].number, 1.0);
  EXPECT_FALSE(tokens[4].number.has_value());
}

TEST(Tokenizer, NumberWordsUpToTwenty) {
  EXPECT_EQ(Tokenize("twenty")[0].number, 20.0);
  EXPECT_EQ(Tokenize("seven")[0].number, 7.0);
  EXPECT_FALSE(Tokenize("thirty")[0].number.has_value());
}

TEST(Tokenizer, TimeEqualsIsThreeTokens) {
  const std::vector<Token> tokens = Tokenize("at t=12");
  EXPECT_EQ(Words("at t=12"), (WordList{"at", "t", "=", "12"}));
  EXPECT_EQ(tokens[3].number, 12.0);
}

TEST(Tokenizer, NumberAndUnitStuckTogetherSplit) {
  EXPECT_EQ(Words("5s ago"), (WordList{"5", "s", "ago"}));
  EXPECT_EQ(Words("2.5sec"), (WordList{"2.5", "sec"}));
  EXPECT_EQ(Words("the 2nd ball"), (WordList{"the", "2nd", "ball"}));
}

TEST(Tokenizer, CommasAreTokensAndOtherClauseMarksBecomeCommas) {
  EXPECT_EQ(Words("if there is a ball, touch it"),
            (WordList{"if", "there", "is", "a", "ball", ",", "touch", "it"}));
  EXPECT_EQ(Words("touch it; then lift it."), (WordList{"touch", "it", ",", "then", "lift", "it"}));
}

TEST(Tokenizer, DashesInEverySpellingBecomeOneDash) {
  const WordList expected = {"the", "red", "ball", "-", "no", "-", "the", "blue", "one"};
  EXPECT_EQ(Words("the red ball — no — the blue one"), expected);
  EXPECT_EQ(Words("the red ball–no–the blue one"), expected);
  EXPECT_EQ(Words("the red ball -- no -- the blue one"), expected);
  EXPECT_EQ(Words("the red ball - no - the blue one"), expected);
}

TEST(Tokenizer, HyphenInsideAWordStays) {
  EXPECT_EQ(Words("the left-most ball"), (WordList{"the", "left-most", "ball"}));
}

TEST(Tokenizer, PunctuationRunsCollapseAndEdgesAreTrimmed) {
  EXPECT_EQ(Words(", touch it ,, — now!"), (WordList{"touch", "it", "-", "now"}));
}

TEST(Tokenizer, ContractionsAreSpelledOut) {
  EXPECT_EQ(Words("what's where's it's there's"),
            (WordList{"what", "is", "where", "is", "it", "is", "there", "is"}));
  EXPECT_EQ(Words("don't isn't can't won't"),
            (WordList{"do", "not", "is", "not", "can", "not", "will", "not"}));
  EXPECT_EQ(Words("you're I'm I'd"), (WordList{"you", "are", "i", "am", "i", "would"}));
}

TEST(Tokenizer, CurlyApostropheIsAnApostrophe) {
  EXPECT_EQ(Words("where’s the ball"), (WordList{"where", "is", "the", "ball"}));
}

TEST(Tokenizer, QuotesAndQuestionMarksAreDropped) {
  EXPECT_EQ(Words("is there a \"red\" ball?"), (WordList{"is", "there", "a", "red", "ball"}));
}

TEST(Tokenizer, UnknownBytesStayInTheWord) {
  EXPECT_EQ(Words("touch the bälle"), (WordList{"touch", "the", "bälle"}));
}

}  // namespace
}  // namespace simrip::language
