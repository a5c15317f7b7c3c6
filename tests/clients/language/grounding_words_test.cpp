// SimRip tests — words grounded over the "grounding" scene (seed 0), planning only: colour,
// shape, size, perspective, relations, tense, ordinals and superlatives, combinations,
// conditionals, corrections, manner, questions. Every expected referent is a name of the
// plant's truth. After the user changed seats, on the user's left are the green ball and the
// other heavy blue block; before, the heavy and light blue blocks, the red block, the blue
// ball and the green ball were. The robot's left is its body's (+y): the red block; on its
// right lie the two balls; the blue blocks are on its midline.
#include "tests/clients/language/utterance_suite.hpp"

namespace simrip::language_testing {
namespace {

class GroundingWords : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { scene_ = new SceneUnderTest({"--scenario", "grounding", "--seed", "0"}, kGroundingSettled); }
  static void TearDownTestSuite() { delete scene_; }
  void Check(const std::vector<UtteranceCase>& cases) {
    language::Conversation conversation(scene_->api, /*act=*/false);
    RunCases(*scene_, conversation, cases);
  }
  static SceneUnderTest* scene_;
};
SceneUnderTest* GroundingWords::scene_ = nullptr;

const std::string kGreen = "green ball", kBall = "blue ball", kRed = "red block";
const std::string kHeavy = "heavy blue", kLight = "light blue", kOther = "other heavy blue";

TEST_F(GroundingWords, ColourShapeAndTheirAbsence) {
  Check({
      {"touch the blue ball", Status::kPlanned, {kBall}},
      {"touch the green ball", Status::kPlanned, {kGreen}},
      {"touch the green one", Status::kPlanned, {kGreen}},
      {"touch the red thing", Status::kPlanned, {kRed}},
      {"touch the red cube", Status::kPlanned, {kRed}},
      {"point at the green sphere", Status::kPlanned, {kGreen}},
      {"look at the red object", Status::kPlanned, {kRed}},
      {"touch the blue block", Status::kClarify, {}, "Which blue block"},
      {"touch the ball", Status::kClarify, {}, "Which ball"},
      {"touch the red ball", Status::kNothingDone, {}, "There is no red ball"},
      {"touch the black ball", Status::kNothingDone, {}, "never seen anything black"},
      {"touch the yellow block", Status::kNothingDone, {}, "never seen anything yellow"},
      UtteranceCase::OneOf("touch a blue block", Status::kPlanned, {kHeavy, kLight, kOther}),
  });
}

TEST_F(GroundingWords, PerspectiveAndRelationsNow) {
  Check({
      {"touch the blue block on my left", Status::kPlanned, {kOther}},
      {"touch the block on my left", Status::kPlanned, {kOther}},
      {"touch the ball on my left", Status::kPlanned, {kGreen}},
      {"touch the ball on my right", Status::kPlanned, {kBall}},
      {"touch the ball that is on my right", Status::kPlanned, {kBall}},
      {"touch the ball on your left", Status::kNothingDone, {}},
      {"touch the ball on your right", Status::kClarify, {}},
      {"touch the block on your left", Status::kPlanned, {kRed}},
      {"touch the block closest to me", Status::kPlanned, {kOther}},
      {"touch the block closest to you", Status::kPlanned, {kLight}},
      {"touch the blue block near you", Status::kClarify, {}},
      {"touch the ball between the red block and the green ball", Status::kNothingDone, {}},
      {"touch the ball left of the green ball", Status::kNothingDone, {}},
      {"touch the block between me and the green ball", Status::kPlanned, {kOther}},
      {"what is between you and the red block", Status::kAnswered, {kHeavy}, "Between the red block and me"},
      {"touch the ball between me and the red block", Status::kNothingDone, {}},
  });
}

TEST_F(GroundingWords, TheTenseLooksBack) {
  Check({
      {"touch the blue block that was on my right", Status::kPlanned, {kOther}},
      {"touch the ball that was on my right", Status::kPlanned, {kBall}},
      {"touch the red block that was on my left", Status::kPlanned, {kRed}},
      {"touch the ball that was on my left", Status::kPlanned, {kBall}},
      {"touch the blue block that was on my left", Status::kClarify, {}, "Which blue block"},
      {"touch the heavy blue block that was on my left", Status::kPlanned, {kHeavy, kLight}, "weigh", true},
      {"touch the heavy blue block that is on my left", Status::kPlanned, {kOther}, "weigh"},
      {"touch the light blue block that was on my left", Status::kPlanned, {kHeavy, kLight}, "weigh", true},
      {"touch the block that was on my left at the start", Status::kClarify, {}},
      {"touch the red block that was on my left at the start", Status::kPlanned, {kRed}},
      {"touch the ball that was on my right at the start", Status::kNothingDone, {}},
  });
}

TEST_F(GroundingWords, OrdinalsAndSuperlatives) {
  Check({
      {"touch the leftmost block", Status::kPlanned, {kOther}},
      {"touch the rightmost block", Status::kPlanned, {kRed}},
      {"touch the leftmost ball", Status::kPlanned, {kGreen}},
      {"touch the rightmost ball", Status::kPlanned, {kBall}},
      {"touch the first ball", Status::kPlanned, {kGreen}},
      {"touch the second ball", Status::kPlanned, {kBall}},
      {"touch the third ball", Status::kNothingDone, {}, "only 2"},
      {"touch the biggest ball", Status::kPlanned, {kGreen}},
      {"touch the smallest ball", Status::kPlanned, {kBall}},
      {"touch the small ball", Status::kPlanned, {kBall}},
      {"touch the big ball", Status::kPlanned, {kGreen}},
      {"touch the heaviest block", Status::kPlanned, {kOther, kHeavy, kLight, kRed}, "weigh", true},
      {"touch the big block", Status::kClarify, {}},
  });
}

TEST_F(GroundingWords, CombinationsConditionsCorrectionsAndManner) {
  Check({
      {"touch the blue ball and the green ball", Status::kPlanned, {kBall, kGreen}},
      {"touch the red block, the green ball and the blue ball", Status::kPlanned, {kRed, kGreen, kBall}},
      {"don't touch the red block", Status::kNothingDone, {}, "All right, I will not touch the red block."},
      {"don't touch the red block, touch the blue ball", Status::kPlanned, {kBall}, "I will not touch the red block"},
      {"do not give me the blue ball", Status::kNothingDone, {}, "I will not give you the blue ball"},
      {"touch the purple ball, the pink block or the green ball", Status::kPlanned, {kGreen}},
      {"touch the red block or the blue ball", Status::kPlanned, {kRed}},
      {"touch the purple ball or the blue ball", Status::kPlanned, {kBall}},
      {"touch the purple ball or the pink block", Status::kNothingDone, {}},
      {"touch all the balls", Status::kPlanned, {kBall, kGreen}, "", true},
      {"touch all the blocks except the red one", Status::kPlanned, {kHeavy, kLight, kOther}, "", true},
      {"touch every ball except the green one", Status::kPlanned, {kBall}},
      {"instead of the red block, take the blue ball", Status::kPlanned, {kBall}},
      {"together with the green ball, take the blue ball", Status::kPlanned, {kBall, kGreen}},
      {"before touching the green ball, touch the blue ball", Status::kPlanned, {kBall, kGreen}},
      {"after touching the green ball, touch the blue ball", Status::kPlanned, {kGreen, kBall}},
      {"touch the green ball and then point at the red block", Status::kPlanned, {kGreen, kRed}},
      {"if there is a green ball, touch it", Status::kPlanned, {kGreen}},
      {"if there's a green ball touch it", Status::kPlanned, {kGreen}},
      {"if there is a black ball, touch it", Status::kNothingDone, {}, "black"},
      {"if there is a red ball, touch it", Status::kNothingDone, {}, "no red ball"},
      {"if there is no black ball, touch the red block", Status::kPlanned, {kRed}},
      {"if there is no green ball, touch the red block", Status::kNothingDone, {}, "There is a green ball"},
      {"pick up the red block — no — the blue ball", Status::kPlanned, {kBall}},
      {"touch the red block, sorry, the green ball", Status::kPlanned, {kGreen}},
      {"pick up the red block, I mean the green one", Status::kNothingDone, {}},
      {"slowly touch the blue ball", Status::kPlanned, {kBall}},
      {"touch the green ball quickly", Status::kPlanned, {kGreen}},
  });
}

TEST_F(GroundingWords, ActionsPlanTheRightSteps) {
  Check({
      {"pick up the red block", Status::kPlanned, {kRed}},
      {"lift the blue ball", Status::kPlanned, {kBall}},
      {"weigh the green ball", Status::kPlanned, {kGreen}},
      {"give me the blue ball", Status::kPlanned, {kBall}},
      {"hand me the green ball", Status::kPlanned, {kGreen}},
      {"put the blue ball on the red block", Status::kPlanned, {kBall}},
      {"put the blue ball next to the red block", Status::kPlanned, {kBall}},
      {"put the green ball beside the blue ball", Status::kPlanned, {kGreen}},
      {"put the blue ball behind the red block", Status::kPlanned, {kBall}},
      {"put the blue ball in front of the red block", Status::kPlanned, {kBall}},
      {"put the blue ball between the red block and the green ball", Status::kPlanned, {kBall}},
      {"put the green ball away from the blue ball", Status::kPlanned, {kGreen}},
      {"touch the red block with the blue ball", Status::kPlanned, {kBall, kRed}},
      {"drop the blue ball", Status::kNothingDone, {}, "not holding"},
      {"frobnicate the blue ball", Status::kNotUnderstood, {}, "frobnicate"},
  });
}

TEST_F(GroundingWords, QuestionsAnsweredFromMemory) {
  Check({
      {"what is on my left", Status::kAnswered, {kGreen, kOther}, "On your left", true},
      {"what is on my right", Status::kAnswered, {kRed, kHeavy, kBall, kLight}, "On your right", true},
      {"what was on my right at the start", Status::kAnswered, {kOther}, "at the start"},
      {"what is on your left", Status::kAnswered, {kRed}, "On my left"},
      {"what is on your right", Status::kAnswered, {kGreen, kBall}, "On my right", true},
      {"how many blue blocks are there", Status::kAnswered, {kHeavy, kOther, kLight}, "3 blue blocks", true},
      {"how many balls are there", Status::kAnswered, {kGreen, kBall}, "2 balls", true},
      {"how many yellow balls are there", Status::kAnswered, {}, "none"},
      {"is there a green ball", Status::kAnswered, {kGreen}, "Yes"},
      {"is there a red ball", Status::kAnswered, {}, "No"},
      {"is there a ball on my left", Status::kAnswered, {kGreen}, "Yes"},
      {"what colour is the ball on my left", Status::kAnswered, {kGreen}, "green"},
      {"what color is the block on my left", Status::kAnswered, {kOther}, "blue"},
      {"what shape is the red one", Status::kAnswered, {kRed}, "block"},
      {"where is the red block", Status::kAnswered, {kRed}, "on your right"},
      {"where is the green ball", Status::kAnswered, {kGreen}, "on your left"},
      {"how heavy is the red block", Status::kPlanned, {kRed}, "weigh"},
      {"what are you holding", Status::kAnswered, {}, "nothing"},
      {"what did I move", Status::kAnswered, {}, "did not see you move anything"},
      {"what did you touch", Status::kAnswered, {}, "not touched anything"},
      {"where will the blue ball be in 2 seconds", Status::kAnswered, {kBall}, "will be at"},
  });
}

TEST_F(GroundingWords, WhichQuestionsNarrowAndRank) {
  Check({
      {"which ball is on my left", Status::kAnswered, {kGreen}, "ball (o"},
      {"which ball is on my left", Status::kAnswered, {kGreen}, "is on your left."},
      {"which blocks are on my right", Status::kAnswered, {kRed, kHeavy, kLight}, "are on your right", true},
      {"which block was on my right at the start", Status::kAnswered, {kOther}, "was on your right at the start"},
      {"which block is closest to me", Status::kAnswered, {kOther}, "is closest to you"},
      {"which of the blocks is closest to you", Status::kAnswered, {kLight}, "is closest to me"},
      {"which ball is on your left", Status::kAnswered, {}, "None"},
      {"which ball is red", Status::kAnswered, {}, "None"},
      {"which thing is green", Status::kAnswered, {kGreen}, "is green"},
      {"what did you weigh", Status::kAnswered, {}, "not weighed anything"},
      {"what did you put down", Status::kAnswered, {}, "not put anything down"},
      {"touch the ball that you dropped", Status::kNothingDone, {}, "I know of no ball"},
  });
}

TEST_F(GroundingWords, RelativeClausesOfPropertiesAndTheirNegation) {
  Check({
      {"touch the ball that is blue", Status::kPlanned, {kBall}},
      {"touch the ball that is not on my left", Status::kPlanned, {kBall}},
      {"touch the ball that isn't blue", Status::kPlanned, {kGreen}},
      {"touch the block that is not blue", Status::kPlanned, {kRed}},
      {"touch the blue block that is not on my right", Status::kPlanned, {kOther}},
      {"touch the ball that was not on my left at the start", Status::kNothingDone, {}},
      {"touch all the blocks that are not red", Status::kPlanned, {kHeavy, kOther, kLight}, "", true},
  });
}

TEST_F(GroundingWords, CountsTakeJustSoMany) {
  Check({
      {"touch two balls", Status::kPlanned, {kBall, kGreen}, "", true},
      {"touch the two balls", Status::kPlanned, {kBall, kGreen}, "", true},
      {"touch the three blue blocks", Status::kPlanned, {kHeavy, kOther, kLight}, "", true},
      {"touch the two blue blocks", Status::kNothingDone, {}, "3 blue blocks, not 2"},
      {"touch the two blue blocks that were on my left", Status::kPlanned, {kHeavy, kLight}, "", true},
      {"touch three balls", Status::kNothingDone, {}, "only 2 balls"},
      {"touch two red blocks", Status::kNothingDone, {}, "only one red block"},
      {"if there are two balls, touch them", Status::kPlanned, {kBall, kGreen}, "", true},
      {"if there are blue blocks, touch them", Status::kPlanned, {kHeavy, kOther, kLight}, "", true},
  });
}

TEST_F(GroundingWords, YesNoQuestionsTestTheirSubject) {
  Check({
      {"is the green ball on my left", Status::kAnswered, {kGreen}, "Yes: the green ball"},
      {"is the blue ball on my left", Status::kAnswered, {kBall}, "is not on your left."},
      {"was the blue ball on my left at the start", Status::kAnswered, {kBall}, "Yes"},
      {"is the ball on my left green", Status::kAnswered, {kGreen}, "Yes"},
      {"is the green ball blue", Status::kAnswered, {kGreen}, "No"},
      {"is the block on my left closest to me", Status::kAnswered, {kOther}, "Yes"},
      {"is the red block closest to me", Status::kAnswered, {kRed}, "No"},
      {"is the red block heavy", Status::kPlanned, {kRed}, "weigh"},
      {"is the ball on my right", Status::kClarify, {}, "Which ball"},
      {"is the black ball on my left", Status::kAnswered, {}, "never seen anything black"},
      {"are the balls on my left", Status::kAnswered, {kGreen, kBall}, "No: only the green ball", true},
      {"are the balls on my left at the start", Status::kAnswered, {kGreen, kBall}, "Yes", true},
  });
}

}  // namespace
}  // namespace simrip::language_testing
