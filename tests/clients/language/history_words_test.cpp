// SimRip tests — memory and sizes over "glance_and_drag" (seed 1): the robot glances at the
// user (seat y = 0, head at x = 0.75), then watches five tokens while the user drags the red
// ball toward their edge. Planning only; where the answer is a place or a side, it is checked
// against the plant's truth at the time the answer is about.
#include <cmath>

#include "tests/clients/language/utterance_suite.hpp"

namespace simrip::language_testing {
namespace {

using nlohmann::json;

const std::string kRed = "red ball", kBlue = "blue block", kGreen = "green ball", kYellow = "yellow block",
                  kPurple = "purple ball";
//! The user's seat in glance_and_drag: facing −x from (0.75, 0), their left is −y in W.
constexpr double kUserX = 0.75;

std::int64_t SampleTick(double t) { return std::llround(t * 100) / 10 * 10; }

//! The answer's position equals the truth at the answer's time within 3 cm.
auto WhereTrulyWas(const std::string& name) {
  return [name](SceneUnderTest& scene, const Reply& reply) {
    const json& facts = reply.json["facts"];
    const std::int64_t tick = SampleTick(facts["t"].get<double>());
    scene.demo.WaitForTruth(tick);
    const TruePoint truth = scene.demo.TruePosition(name, tick);
    EXPECT_LT(std::hypot(truth[0] - facts["position"][0].get<double>(), truth[1] - facts["position"][1].get<double>()), 0.03)
        << name << " truly at " << truth[0] << ", " << truth[1];
  };
}

//! The prediction equals where the truth has the object now, within 3 cm (it is at rest).
auto WillTrulyBe(const std::string& name) {
  return [name](SceneUnderTest& scene, const Reply& reply) {
    const std::int64_t tick = scene.demo.TruthTick();
    const TruePoint truth = scene.demo.TruePosition(name, tick);
    const json& p = reply.json["facts"]["position"];
    EXPECT_LT(std::hypot(truth[0] - p[0].get<double>(), truth[1] - p[1].get<double>()), 0.03);
  };
}

//! The objects the answer lists hold every one that truly lies more than 4 cm to the user's
//! `side` (+1 left, −1 right) at `tick` (the latest truth when negative), and none that lies
//! more than 4 cm to the other side: nearer the line the model's error may decide.
auto TrulyOnThe(double side, std::int64_t at = -1) {
  return [side, at](SceneUnderTest& scene, const Reply& reply) {
    const std::int64_t tick = at < 0 ? scene.demo.TruthTick() : at;
    const std::vector<std::string> said = AboutOf(scene, reply);
    for (const std::string& name : scene.demo.TrueNames()) {
      const TruePoint p = scene.demo.TruePosition(name, tick);
      const double lateral = -p[1] * side;  // facing −x, the user's left is −y
      const bool listed = std::find(said.begin(), said.end(), name) != said.end();
      if (lateral > 0.04) {
        EXPECT_TRUE(listed) << name << " is truly there";
      }
      if (lateral < -0.04) {
        EXPECT_FALSE(listed) << name << " is truly on the other side";
      }
    }
  };
}

//! The plan acts on the ball truly nearest the user's head.
auto TrulyNearestBall() {
  return [](SceneUnderTest& scene, const Reply& reply) {
    const std::int64_t tick = scene.demo.TruthTick();
    std::string nearest;
    double best = 1e9;
    for (const std::string& name : {kRed, kGreen, kPurple}) {
      const TruePoint p = scene.demo.TruePosition(name, tick);
      if (const double d = std::hypot(p[0] - kUserX, p[1]); d < best) best = d, nearest = name;
    }
    EXPECT_EQ(AboutOf(scene, reply), (std::vector<std::string>{nearest}));
  };
}

class HistoryWords : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { scene_ = new SceneUnderTest({"--scenario", "glance_and_drag", "--seed", "1"}, 10.0); }
  static void TearDownTestSuite() { delete scene_; }
  void Check(const std::vector<UtteranceCase>& cases) {
    language::Conversation conversation(scene_->api, /*act=*/false);
    RunCases(*scene_, conversation, cases);
  }
  static SceneUnderTest* scene_;
};
SceneUnderTest* HistoryWords::scene_ = nullptr;

TEST_F(HistoryWords, WhatTheUserMovedAndWhereThingsWere) {
  Check({
      {"what did I move", Status::kAnswered, {kRed}, "You moved"},
      {"touch the ball that I moved", Status::kPlanned, {kRed}},
      {"touch the thing that I moved", Status::kPlanned, {kRed}},
      {"what colour is the ball that I moved", Status::kAnswered, {kRed}, "red"},
      {"touch the block that I moved", Status::kNothingDone, {}},
      {"where is the red ball", Status::kAnswered, {kRed}, "", false, WhereTrulyWas(kRed)},
      {"where was the red ball at the start", Status::kAnswered, {kRed}, "at the start", false, WhereTrulyWas(kRed)},
      {"where was the red ball before I moved it", Status::kAnswered, {kRed}, "", false, WhereTrulyWas(kRed)},
      {"where was the red ball 2 seconds ago", Status::kAnswered, {kRed}, "ago", false, WhereTrulyWas(kRed)},
      {"where was the blue block at the start", Status::kAnswered, {kBlue}, "", false, WhereTrulyWas(kBlue)},
      {"where will the red ball be in 2 seconds", Status::kAnswered, {kRed}, "will be at", false, WillTrulyBe(kRed)},
      {"where was the red ball 1000 seconds ago", Status::kAnswered, {}, "before that"},
      {"what were you holding", Status::kAnswered, {}, "not held anything"},
      {"what did you touch", Status::kAnswered, {}, "not touched anything"},
  });
}

TEST_F(HistoryWords, SidesFromTheUsersSeatNowAndAtTheStart) {
  Check({
      {"what is on my left", Status::kAnswered, {kBlue, kGreen, kYellow, kPurple}, "On your left", true, TrulyOnThe(+1)},
      {"what is on my right", Status::kAnswered, {kRed}, "On your right", false, TrulyOnThe(-1)},
      {"what was on my left at the start", Status::kAnswered, {kBlue, kGreen, kYellow, kPurple}, "at the start", true},
      {"touch the ball on my right", Status::kPlanned, {kRed}},
      // The yellow block lies 3 cm left of the user's line of sight, the blue one 15 cm.
      {"touch the block on my left", Status::kPlanned, {kBlue}},
      {"point at the ball closest to me", Status::kPlanned, {kRed}, "", false, TrulyNearestBall()},
      {"touch the ball farthest from me", Status::kPlanned, {kGreen}},
  });
}

TEST_F(HistoryWords, SizesTellTheBlocksApartButNotTheBalls) {
  Check({
      {"touch the big block", Status::kPlanned, {kBlue}},
      {"touch the large block", Status::kPlanned, {kBlue}},
      {"touch the small block", Status::kPlanned, {kYellow}},
      {"touch the little block", Status::kPlanned, {kYellow}},
      {"touch the biggest block", Status::kPlanned, {kBlue}},
      {"touch the smallest block", Status::kPlanned, {kYellow}},
      {"touch the biggest ball", Status::kClarify, {}},
      {"touch the big ball", Status::kClarify, {}},
      {"touch the purple one", Status::kPlanned, {kPurple}},
      {"touch the yellow block or the purple ball", Status::kPlanned, {kYellow}},
      {"how many balls are there", Status::kAnswered, {kRed, kGreen, kPurple}, "3 balls", true},
      {"how many blocks were there at the start", Status::kAnswered, {kBlue, kYellow}, "2 blocks", true},
      {"is there a purple ball", Status::kAnswered, {kPurple}, "Yes"},
  });
}

}  // namespace
}  // namespace simrip::language_testing
