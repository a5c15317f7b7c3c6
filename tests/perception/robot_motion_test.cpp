// SimRip — objects survive the robot's own motion (issue 16): ten tokens in two rows, the robot
// touches the right end of the front row and then looks at the left end of the back row. From
// where the touch left its head, low and along the rows, a turn alone would see tokens hide one
// another; the look rises to see them from above. The plant runs in step with the model and
// clients' commands; no token that never moved may be judged gone, and none may get a second
// id. Truth is read here only.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <future>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "plant/scenarios/layout.hpp"
#include "plant/scenarios/tabletop_scenarios.hpp"
#include "tabletop/tabletop_source.hpp"
#include "world/world.hpp"

namespace simrip {
namespace {

Eigen::Vector3d ToEigen(const Vec3& v) { return {v[0], v[1], v[2]}; }

//! Two rows of five 4.5 cm tokens, balls and blocks alternating, every colour in each row.
Scene TwoRows() {
  Scene scene;
  scene.name = "two_rows";
  scene.seconds = 60.0;
  const char* colours[] = {"red", "green", "blue", "yellow", "purple"};
  for (int row = 0; row < 2; ++row) {
    for (int i = 0; i < 5; ++i) {
      const double x = row == 0 ? -0.2 : 0.0, y = -0.24 + 0.12 * i;
      const bool ball = (row + i) % 2 == 0;
      std::string name = std::string(row == 0 ? "front " : "back ") + colours[i] + (ball ? " ball" : " block");
      scene.objects.push_back(ball ? TokenBall(std::move(name), colours[i], 0.045, 0.03, x, y)
                                   : TokenBlock(std::move(name), colours[i], 0.045, 0.08, x, y));
    }
  }
  return scene;
}

//! The scene's plant and the model in lock-step, a client's commands carried out between ticks.
class Table {
 public:
  explicit Table(const Scene& scene)
      : source_(MakeSceneScenario(scene, 1), 1, model_, {}, TabletopOptions{.perception = {}, .plant_runs_ahead = false}, &robot_),
        truth_(source_.scenario().plant()) {}

  void Run(double seconds) {
    for (const Tick end = tick_ + static_cast<Tick>(seconds * 100.0); tick_ < end;) Step();
  }
  //! Posts `command` and steps until the robot has answered; the command is picked up on the
  //! next tick, so the run does not depend on the client thread's timing.
  CommandOutcome Do(const RobotCommand& command) {
    auto answer = std::async(std::launch::async, [&] { return robot_.Run(command); });
    while (!robot_.Pending() && answer.wait_for(std::chrono::milliseconds(1)) != std::future_status::ready) {
    }
    while (answer.wait_for(std::chrono::seconds(0)) != std::future_status::ready) Step();
    const auto outcome = answer.get();
    EXPECT_TRUE(outcome.has_value()) << outcome.error().message;
    return outcome.value_or(CommandOutcome{});
  }
  //! The model's object nearest to where the named token truly is.
  const ObjectState* ModelOf(const std::string& name) const {
    const ObjectState* best = nullptr;
    for (const ObjectState& object : belief_.objects) {
      if (object.status == ObjectStatus::kGone) continue;
      if (best == nullptr || Distance(object, name) < Distance(*best, name)) best = &object;
    }
    return best;
  }
  double Distance(const ObjectState& object, const std::string& name) const {
    return (ToEigen(object.body.position) - truth_.object(Index(name)).position).norm();
  }
  int Index(const std::string& name) const {
    for (int i = 0; i < truth_.object_count(); ++i) {
      if (truth_.object_spec(i).name == name) return i;
    }
    throw std::invalid_argument("no token " + name);
  }
  Eigen::Vector3d TruePosition(const std::string& name) const { return truth_.object(Index(name)).position; }
  const WorldState& belief() const { return belief_; }
  Eigen::Vector3d CameraPosition() const { return truth_.camera_pose().translation(); }
  //! Radians between the camera's optical axis and straight down.
  double CameraOffVertical() const { return std::acos(std::clamp(-truth_.camera_pose().linear().col(2).z(), -1.0, 1.0)); }
  const std::vector<Event>& events() const { return events_; }

 private:
  void Step() {
    ++tick_;
    world_.Step(source_.InputFor(tick_, world_), events_);
    belief_ = world_.Save();
  }

  WorldModel model_;
  RobotCommands robot_;
  TabletopSource source_;
  PlantTruth truth_;
  World world_{model_};
  WorldState belief_;
  std::vector<Event> events_;
  Tick tick_ = 0;
};

RobotCommand Command(CommandAction action) {
  RobotCommand command;
  command.action = action;
  return command;
}

TEST(RobotMotionTest, ALookAcrossTheRowsAfterATouchRisesToSeeThemFromAboveAndLosesNothing) {
  const Scene scene = TwoRows();
  Table table(scene);
  table.Run(3.0);
  ASSERT_EQ(table.belief().objects.size(), 10u) << "every token should be seen from the watching pose";
  std::set<ObjectId> ids;
  for (const ObjectState& object : table.belief().objects) ids.insert(object.id);

  const ObjectState* right = table.ModelOf("front red ball");
  ASSERT_NE(right, nullptr);
  RobotCommand touch = Command(CommandAction::kTouch);
  touch.object = CommandTarget{right->id, right->body.position, {0.045, 0.045, 0.045}};
  EXPECT_TRUE(table.Do(touch).succeeded);
  RobotCommand look = Command(CommandAction::kLookAt);
  look.point = Vec3{0.0, 0.24, 0.0225};
  EXPECT_TRUE(table.Do(look).succeeded);
  // As reported, a turn alone left the head low on the robot's right, looking along the rows,
  // where tokens hid one another; now the touch ends looking from above, and the look sees
  // its target from high up, its axis near vertical.
  EXPECT_GE(table.CameraPosition().z(), 0.3);
  EXPECT_LE(table.CameraOffVertical(), M_PI / 4);
  table.Run(12.0);

  int gone = 0;
  for (const Event& event : table.events()) gone += event.type == EventType::kDisappeared;
  std::printf("after the touch and the look: %zu objects, %d judged gone\n", table.belief().objects.size(), gone);
  EXPECT_EQ(gone, 0);
  for (const SceneObject& token : scene.objects) {
    const ObjectState* object = table.ModelOf(token.name);
    ASSERT_NE(object, nullptr);
    EXPECT_LT(table.Distance(*object, token.name), 0.03) << token.name;
  }
  for (const ObjectState& object : table.belief().objects) {
    EXPECT_TRUE(ids.contains(object.id)) << "o" << object.id << " is a second id for a token already known";
  }
}

}  // namespace
}  // namespace simrip
