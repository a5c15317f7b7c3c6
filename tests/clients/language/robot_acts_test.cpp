// SimRip tests — utterances the robot carries out on the "grounding" scene (seed 3), each
// test from a fresh table, each checked against the plant's truth afterwards: what the robot's hand
// touched, what it lifted, where it set things down, what weighing read. The truth is read
// by the tests only; the client knows the table through the API alone.
#include <cmath>

#include "tests/clients/language/utterance_suite.hpp"

namespace simrip::language_testing {
namespace {

using nlohmann::json;

const std::string kGreen = "green ball", kBall = "blue ball", kRed = "red block";
const std::string kHeavy = "heavy blue";

//! The last step of `action` the reply's robot carried out.
const json& LastDone(const Reply& reply, const std::string& action) {
  static const json kNone;
  const json* found = &kNone;
  if (!reply.json.contains("done")) return kNone;
  for (const json& step : reply.json["done"]) {
    if (step["command"]["action"] == action) found = &step;
  }
  return *found;
}

std::int64_t TickOf(double t) { return std::llround(t * 100); }

//! The truth tick by which everything the reply did has happened.
std::int64_t EndTick(SceneUnderTest& scene, const Reply& reply) {
  std::int64_t end = 0;
  for (const json& step : reply.json.value("done", json::array())) {
    end = std::max(end, step["outcome"].value("tick", std::int64_t{0}));
  }
  // The next truth sample after the end: time passes in lock-step only when let.
  const std::int64_t sample = (end / 10 + 1) * 10;
  scene.demo.LetTimePass(0.1);
  scene.demo.WaitForTruth(sample);
  return sample;
}

double Planar(const TruePoint& a, const TruePoint& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

//! While the last touch ran, the robot touched `name` and nothing else.
auto TouchedOnly(const std::string& name) {
  return [name](SceneUnderTest& scene, const Reply& reply) {
    const json& touch = LastDone(reply, "touch");
    ASSERT_FALSE(touch.is_null()) << "no touch was done";
    const std::int64_t from = TickOf(touch["outcome"]["t_start"]), to = TickOf(touch["outcome"]["t_end"]);
    scene.demo.WaitForTruth(to);
    EXPECT_EQ(scene.demo.RobotTouched(from, to), (std::set<std::string>{name}));
  };
}

//! After the reply `name` is in the air: held above the table.
auto Lifted(const std::string& name) {
  return [name](SceneUnderTest& scene, const Reply& reply) {
    EXPECT_GT(scene.demo.TruePosition(name, EndTick(scene, reply))[2], 0.06) << name << " is not up";
  };
}

//! After the reply `name` rests on the table (its centre below 3 cm: every token is ≤ 5 cm).
auto OnTheTable(const std::string& name) {
  return [name](SceneUnderTest& scene, const Reply& reply) {
    EXPECT_LT(scene.demo.TruePosition(name, EndTick(scene, reply))[2], 0.03) << name << " is not on the table";
  };
}

//! The last weighing read `name`'s true mass within 0.03 kg.
auto ReadsTheMass(const std::string& name) {
  return [name](SceneUnderTest& scene, const Reply& reply) {
    const json& weigh = LastDone(reply, "weigh");
    ASSERT_FALSE(weigh.is_null()) << "nothing was weighed";
    EXPECT_NEAR(weigh["outcome"]["weight"]["value"].get<double>(), scene.demo.TrueMass(name), 0.03);
  };
}

//! The answer's position of the object equals the truth at the answer's time, within 3 cm.
auto WhereTrulyWas(const std::string& name) {
  return [name](SceneUnderTest& scene, const Reply& reply) {
    const json& facts = reply.json["facts"];
    const std::int64_t tick = TickOf(facts["t"].get<double>()) / 10 * 10;  // a truth sample
    scene.demo.WaitForTruth(tick);
    const TruePoint truth = scene.demo.TruePosition(name, tick);
    const TruePoint said{facts["position"][0].get<double>(), facts["position"][1].get<double>(), 0.0};
    EXPECT_LT(Planar(truth, said), 0.03) << name << " truly at " << truth[0] << ", " << truth[1];
  };
}

//! The user's gaze on the table, from the model's frame of the user: behind and in front of
//! an object are along it.
TruePoint UserForward(SceneUnderTest& scene) {
  auto relations = scene.api.Get("/v1/relations?t=latest&viewer=user&relation=near");
  if (!relations) throw std::runtime_error(relations.error().message);
  const json& f = (*relations)["frame"]["forward"];
  return {f[0].get<double>(), f[1].get<double>(), 0.0};
}

//! After the reply `name` lies `side` (+1 behind, -1 in front) of `ref` in the user's view.
auto Beyond(const std::string& name, const std::string& ref, double side) {
  return [=](SceneUnderTest& scene, const Reply& reply) {
    const std::int64_t tick = EndTick(scene, reply);
    const TruePoint p = scene.demo.TruePosition(name, tick), r = scene.demo.TruePosition(ref, tick);
    const TruePoint f = UserForward(scene);
    EXPECT_GT(side * ((p[0] - r[0]) * f[0] + (p[1] - r[1]) * f[1]), 0.03) << name << " is not where it was put";
    EXPECT_LT(p[2], 0.03) << name << " is not on the table";
  };
}

//! After the reply `name` lies at least 5 cm nearer the user's head than before, on the table.
auto NearerTheUser(const std::string& name) {
  return [name](SceneUnderTest& scene, const Reply& reply) {
    const std::int64_t before = TickOf(reply.json["done"][0]["outcome"]["t_start"].get<double>()) / 10 * 10;
    const std::int64_t after = EndTick(scene, reply);
    auto relations = scene.api.Get("/v1/relations?t=latest&viewer=user&relation=near");
    ASSERT_TRUE(relations.has_value());
    const json& head = (*relations)["frame"]["origin"];
    const TruePoint user{head[0].get<double>(), head[1].get<double>(), 0.0};
    EXPECT_LT(Planar(scene.demo.TruePosition(name, after), user), Planar(scene.demo.TruePosition(name, before), user) - 0.05);
    EXPECT_LT(scene.demo.TruePosition(name, after)[2], 0.03);
  };
}

//! After the reply `bottom` stands where `top` stood before it, and `top` rests on it.
auto Under(const std::string& bottom, const std::string& top) {
  return [=](SceneUnderTest& scene, const Reply& reply) {
    const std::int64_t before = TickOf(reply.json["done"][0]["outcome"]["t_start"].get<double>()) / 10 * 10;
    const std::int64_t after = EndTick(scene, reply);
    const TruePoint was = scene.demo.TruePosition(top, before);
    const TruePoint b = scene.demo.TruePosition(bottom, after), t = scene.demo.TruePosition(top, after);
    EXPECT_LT(Planar(b, was), 0.02) << bottom << " is not where " << top << " stood";
    EXPECT_LT(b[2], 0.03) << bottom << " is not on the table";
    EXPECT_LT(Planar(t, b), 0.015) << top << " is not centred on " << bottom;
    EXPECT_GT(t[2], 0.05) << top << " is not up on " << bottom;
  };
}

auto All(std::vector<std::function<void(SceneUnderTest&, const Reply&)>> checks) {
  return [checks](SceneUnderTest& scene, const Reply& reply) {
    for (const auto& check : checks) check(scene, reply);
  };
}

//! Each test starts from the scene as scripted: a robot that knocked something in one test
//! must not make the next fail for a reason of its own.
void OnAFreshTable(const std::vector<UtteranceCase>& cases) {
  SceneUnderTest scene({"--scenario", "grounding", "--seed", "3"}, kGroundingSettled);
  language::Conversation conversation(scene.api);
  RunCases(scene, conversation, cases);
}

TEST(RobotActs, WeighsThenKnowsTheWeightAndTouchesWhatItWeighed) {
  OnAFreshTable({
      {"weigh the red block", Status::kDone, {kRed}, "Weighed", false, ReadsTheMass(kRed)},
      {"how heavy is the red block", Status::kAnswered, {kRed}, "heavy"},
      {"touch the block that you weighed", Status::kDone, {kRed}, "Touched", false, TouchedOnly(kRed)},
      {"what did you touch", Status::kAnswered, {kRed}, "I touched"},
      {"what did you weigh", Status::kAnswered, {kRed}, " kg"},
  });
}

TEST(RobotActs, WeighsWhenAskedHowHeavy) {
  OnAFreshTable({
      {"how heavy is the green ball", Status::kAnswered, {kGreen}, "light", false, ReadsTheMass(kGreen)},
      {"is the green ball heavy", Status::kAnswered, {kGreen}, "No: the green ball"},
      {"what were you holding at the start", Status::kAnswered, {}, "nothing"},
  });
}

TEST(RobotActs, PicksUpHoldsAndPutsBehind) {
  OnAFreshTable({
      {"pick up the red block", Status::kDone, {kRed}, "Picked up", false, Lifted(kRed)},
      {"what are you holding", Status::kAnswered, {kRed}, "I am holding"},
      {"drop the green ball", Status::kNothingDone, {}, "not holding"},
      {"put it behind the green ball", Status::kDone, {kRed}, "Put", false, Beyond(kRed, kGreen, +1.0)},
  });
}

TEST(RobotActs, PutsInFront) {
  OnAFreshTable({
      {"put the red block in front of the green ball", Status::kDone, {kRed}, "put", false, Beyond(kRed, kGreen, -1.0)},
  });
}

TEST(RobotActs, PutsABlockUnderABallButNoBallUnderABlock) {
  OnAFreshTable({
      {"put the blue ball under the red block", Status::kNothingDone, {}, "nothing stays on top of a ball"},
      {"put the red block under the green ball", Status::kDone, {kRed, kGreen}, "", true, Under(kRed, kGreen)},
  });
}

TEST(RobotActs, LiftsAndDrops) {
  OnAFreshTable({
      {"lift the red block", Status::kDone, {kRed}, "Picked up", false, Lifted(kRed)},
      {"drop it", Status::kDone, {kRed}, "Dropped", false, OnTheTable(kRed)},
      {"what did you drop", Status::kAnswered, {kRed}, "I put down"},
  });
}

TEST(RobotActs, GivesTheUserTheBlock) {
  OnAFreshTable({
      {"give me the red block", Status::kDone, {kRed}, "put", false, NearerTheUser(kRed)},
  });
}

TEST(RobotActs, TouchesSlowlyAndRemembersWhereItWasBefore) {
  OnAFreshTable({
      {"look at the blue ball", Status::kDone, {kBall}, "Looked at"},
      {"touch the blue ball slowly", Status::kDone, {kBall}, "Touched", false,
       All({TouchedOnly(kBall), [](SceneUnderTest&, const Reply& reply) {
              EXPECT_EQ(LastDone(reply, "touch")["outcome"]["manner"], "slow");
            }})},
      {"where was the blue ball before you touched it", Status::kAnswered, {kBall}, "", false, WhereTrulyWas(kBall)},
  });
}

TEST(RobotActs, TouchesTheHeavyBlueBlockThatWasOnTheUsersLeft) {
  OnAFreshTable({
      {"touch the heavy blue block that was on my left", Status::kDone, {kHeavy}, "Weighed", false, TouchedOnly(kHeavy)},
      {"what did you touch", Status::kAnswered, {kHeavy}, "I touched"},
  });
}

}  // namespace
}  // namespace simrip::language_testing
