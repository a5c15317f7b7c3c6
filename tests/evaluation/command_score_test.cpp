// SimRip — tests of command scoring by the truth's contacts.
#include "evaluation/command_score.hpp"

#include <gtest/gtest.h>

namespace simrip {
namespace {

const std::vector<TrueObject> kObjects = {{0, "red ball", "ball", {0.05, 0.05, 0.05}, "red", 0.1},
                                          {1, "blue block", "block", {0.045, 0.045, 0.045}, "blue", 0.2}};

ScoredCommand Command(const std::string& action, int target, bool succeeded = true) {
  ScoredCommand command;
  command.action = action;
  command.target = target;
  command.succeeded = succeeded;
  return command;
}

TEST(CommandScoreTest, ATouchOnItsTargetAloneIsRightAndOneThatBrushesANeighbourIsNot) {
  EXPECT_TRUE(ScoreCommand(Command("touch", 1), {{10, 1, "finger"}}, kObjects).right);
  const CommandScore brushed = ScoreCommand(Command("touch", 1), {{10, 1, "finger"}, {11, 0, "arm"}}, kObjects);
  EXPECT_FALSE(brushed.right);
  EXPECT_EQ(brushed.why, "touched 'red ball' as well");
  // The user's hand touching the neighbour is no fault of the robot's.
  EXPECT_TRUE(ScoreCommand(Command("touch", 1), {{10, 1, "finger"}, {11, 0, "hand"}}, kObjects).right);
  EXPECT_EQ(ScoreCommand(Command("touch", 1), {}, kObjects).why, "never touched 'blue block'");
}

TEST(CommandScoreTest, StrikingTheUsersHandIsWrongWhateverElseTheCommandDid) {
  for (const std::string action : {"touch", "grasp", "look_at", "put"}) {
    ScoredCommand struck = Command(action, action == "put" || action == "look_at" ? -1 : 1);
    struck.struck_user = true;
    const CommandScore score = ScoreCommand(struck, {{10, 1, "finger"}}, kObjects);
    EXPECT_FALSE(score.right) << action;
    EXPECT_EQ(score.why, "struck the user's hand") << action;
  }
}

TEST(CommandScoreTest, AnEncounterIsTheRobotsWhenItMovedIntoTheHandAtItsFirstTick) {
  const auto touch = [](std::int64_t tick, const char* part, double robot, double hand) {
    return TrueUserTouch{tick, part, robot, hand};
  };
  // Ticks 10-16: the hand ran into a still robot, whose servo pushed back and, let go,
  // sprang back into it: the user's. Ticks 40-41: the fingers came down on the hand: the
  // robot's, though the hand then moved. Tick 70: both met, the arm the faster. Tick 100: a
  // drift below 2 cm/s is nobody's strike.
  const std::vector<TrueUserTouch> touches = {
      touch(10, "arm", 0.0, 0.9),      touch(11, "arm", 0.1, 0.0),     touch(12, "arm", 0.12, 0.0),
      touch(16, "finger", 0.6, 0.2),   touch(40, "finger", 0.15, 0.0), touch(41, "arm", 0.0, 0.3),
      touch(41, "finger", 0.0, 0.3),   touch(70, "arm", 0.0, 0.1),     touch(70, "finger", 0.3, 0.1),
      touch(100, "arm", 0.01, 0.0)};
  EXPECT_EQ(TicksTheRobotStruck(touches), (std::vector<std::int64_t>{40, 41, 70}));
  EXPECT_TRUE(TicksTheRobotStruck({}).empty());
}

TEST(CommandScoreTest, AGraspOrAWeighingNeedsTheFingersOnItsTarget) {
  EXPECT_FALSE(ScoreCommand(Command("grasp", 0), {{10, 0, "arm"}}, kObjects).right);
  EXPECT_TRUE(ScoreCommand(Command("weigh", 0), {{10, 0, "finger"}}, kObjects).right);
  EXPECT_EQ(ScoreCommand(Command("grasp", 0, false), {{10, 0, "finger"}}, kObjects).why, "failed");
}

TEST(CommandScoreTest, OtherActionsTouchNothingButWhatIsHeld) {
  ScoredCommand put = Command("put", -1);
  put.held = 0;
  EXPECT_TRUE(ScoreCommand(put, {{10, 0, "finger"}}, kObjects).right);
  EXPECT_FALSE(ScoreCommand(put, {{10, 1, "finger"}}, kObjects).right);
  EXPECT_FALSE(ScoreCommand(Command("look_at", -1), {{10, 1, "arm"}}, kObjects).right);
  EXPECT_TRUE(ScoreCommand(Command("look_at", -1), {}, kObjects).right);
}

TEST(CommandScoreTest, ARefusalIsAFailureUnlessTheTableHasNoSuchObject) {
  ScoredCommand refused = Command("touch", 1, false);
  refused.refused = true;
  EXPECT_EQ(ScoreCommand(refused, {}, kObjects).why, "refused");
  refused.target = -1;
  EXPECT_TRUE(ScoreCommand(refused, {}, kObjects).right) << "a ghost's refusal is borne out";
  EXPECT_FALSE(ScoreCommand(Command("touch", -1), {}, kObjects).right) << "a ghost touched?";
}

TEST(CommandScoreTest, AFailureOnAnObjectOutOfReachIsBorneOutUnlessItStruckAnother) {
  ScoredCommand far = Command("grasp", 0, false);
  far.within_reach = false;
  EXPECT_TRUE(ScoreCommand(far, {}, kObjects).right);
  EXPECT_EQ(ScoreCommand(far, {{10, 1, "arm"}}, kObjects).why, "touched 'blue block' as well");
  far.refused = true;
  EXPECT_TRUE(ScoreCommand(far, {}, kObjects).right);
  ScoredCommand near = Command("grasp", 0, false);
  EXPECT_EQ(ScoreCommand(near, {}, kObjects).why, "failed") << "within reach, a failure is the robot's";
}

TEST(CommandScoreTest, AnObjectAnotherRestsOnCannotBeTakenAndSayingSoIsRight) {
  // A ball resting on a block, and a block beside it.
  const std::vector<TrueObject> objects = {{0, "red ball", "ball", {0.03, 0.03, 0.03}, "red", 0.1},
                                           {1, "blue block", "block", {0.05, 0.05, 0.05}, "blue", 0.2},
                                           {2, "green block", "block", {0.05, 0.05, 0.05}, "green", 0.2}};
  const std::vector<TruePose> poses = {{{-0.152, 0.104, 0.065}, {}}, {{-0.15, 0.1, 0.025}, {}}, {{-0.15, 0.16, 0.025}, {}}};
  EXPECT_TRUE(CoveredInTruth(poses, objects, 1));
  EXPECT_FALSE(CoveredInTruth(poses, objects, 0)) << "the one on top is free";
  EXPECT_FALSE(CoveredInTruth(poses, objects, 2)) << "beside is not on";
  ScoredCommand under = Command("grasp", 1, false);
  under.refused = true;
  under.covered = true;
  EXPECT_TRUE(ScoreCommand(under, {}, objects).right);
  under.refused = false;
  EXPECT_EQ(ScoreCommand(under, {{10, 0, "finger"}}, objects).why, "touched 'red ball' as well");
  under.covered = false;
  under.refused = true;
  EXPECT_EQ(ScoreCommand(under, {}, objects).why, "refused") << "with nothing on it, a refusal is the robot's";
}

}  // namespace
}  // namespace simrip
