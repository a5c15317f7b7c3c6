// SimRip — clients' touches on the grounding scene, carried out by the plant's robot while a
// bare world follows: no ghost objects after a touch and a look, and touched balls stay put.
#include "tabletop/robot_commands.hpp"

#include <algorithm>
#include <chrono>
#include <future>
#include <optional>

#include <gtest/gtest.h>

#include "plant/truth_log.hpp"
#include "tabletop/scenario_registry.hpp"
#include "tabletop/tabletop_source.hpp"
#include "world/world.hpp"

namespace simrip {
namespace {

using Answer = std::expected<CommandOutcome, CommandRefusal>;

Eigen::Vector3d ToEigen(const Vec3& v) { return {v[0], v[1], v[2]}; }

//! The grounding scene, `seed`, fed to a bare world (no store) from the script's end pose on,
//! with the plant's truth at hand; commands are run from a client thread while it steps.
class GroundingTable {
 public:
  explicit GroundingTable(std::uint64_t seed)
      : source_(MakeTabletopScenario("grounding", seed), seed, model_, {}, TabletopOptions{{}, false}, &commands_),
        world_(model_) {
    while (!source_.Idle() || world_.tick() < 1000) Step();
    truth_.emplace(source_.scenario().plant());
  }
  ~GroundingTable() { commands_.Close(); }

  void Step() {
    const Tick tick = world_.tick() + 1;
    world_.Step(source_.InputFor(tick, world_), events_);
  }
  void StepFor(Tick ticks) {
    const Tick until = world_.tick() + ticks;
    while (world_.tick() < until) Step();
  }

  //! Posts `command` and steps until the robot answers (or, after `limit` ticks, stops it).
  Answer Run(const RobotCommand& command, Tick limit) {
    const Tick from = world_.tick();
    std::future<Answer> answer = std::async(std::launch::async, [&] { return commands_.Run(command); });
    while (answer.wait_for(std::chrono::milliseconds(0)) != std::future_status::ready) {
      if (world_.tick() > from + limit) {
        commands_.Close();
        break;
      }
      Step();
    }
    return answer.get();
  }

  //! The truth's index of the object named `name`; -1 when there is none.
  int TrueIndex(const std::string& name) const {
    for (int i = 0; i < truth_->object_count(); ++i) {
      if (truth_->object_spec(i).name == name) return i;
    }
    return -1;
  }

  //! What the model believes is the object nearest `where`.
  ObjectState BelievedNearest(const Eigen::Vector3d& where) const {
    const WorldState belief = world_.Save();
    const auto distance = [&](const ObjectState& o) { return (ToEigen(o.body.position) - where).norm(); };
    return *std::min_element(belief.objects.begin(), belief.objects.end(),
                             [&](const ObjectState& a, const ObjectState& b) { return distance(a) < distance(b); });
  }

  //! A touch of a ball as the model believes it.
  static RobotCommand TouchOf(const ObjectState& ball) {
    RobotCommand touch;
    touch.action = CommandAction::kTouch;
    const double d = 2.0 * ball.properties.radius;
    touch.object = CommandTarget{ball.id, ball.body.position, {d, d, d}};
    return touch;
  }

  const PlantTruth& truth() const { return *truth_; }
  const World& world() const { return world_; }
  const std::vector<Event>& events() const { return events_; }

 private:
  const WorldModel model_;
  RobotCommands commands_;
  TabletopSource source_;
  World world_;
  std::vector<Event> events_;
  std::optional<PlantTruth> truth_;
};

TEST(RobotCommandsGhostTest, ATouchThenALookFromLowAndNearMakeNoObjectsTheTableDoesNotHold) {
  // grounding, seed 3: touching the blue ball and looking back at the table leaves the head low
  // and near, from where the far blue block's outline has a blunt corner. Its shape flickered
  // to round every other frame, and each flicker made a 6 cm "blue ball" on top of the block,
  // which ODE pushed off it, out of view: a stream of ghosts while the head stood still.
  GroundingTable table(3);
  const int ball = table.TrueIndex("blue ball");
  ASSERT_GE(ball, 0);
  const WorldState before = table.world().Save();
  ASSERT_EQ(before.objects.size(), 6u);
  const ObjectState believed = table.BelievedNearest(table.truth().object(ball).position);
  ASSERT_EQ(believed.properties.shape, Shape::kBall);
  const Answer touched = table.Run(GroundingTable::TouchOf(believed), 5000);
  ASSERT_TRUE(touched.has_value()) << touched.error().message;
  ASSERT_TRUE(touched->succeeded) << touched->reason;
  RobotCommand look;
  look.action = CommandAction::kLookAt;
  look.point = Vec3{-0.12, -0.02, 0.0};
  const Answer looked = table.Run(look, 5000);
  ASSERT_TRUE(looked.has_value()) << looked.error().message;
  ASSERT_TRUE(looked->succeeded) << looked->reason;
  table.StepFor(1000);  // 10 s of a still head

  const WorldState after = table.world().Save();
  EXPECT_EQ(after.next_id, before.next_id) << "the model made objects the table does not hold";
  for (const ObjectState& object : after.objects) {
    EXPECT_EQ(object.status, ObjectStatus::kVisible) << "o" << object.id;
    double nearest = 1e9;
    for (int i = 0; i < table.truth().object_count(); ++i) {
      nearest = std::min(nearest, (ToEigen(object.body.position) - table.truth().object(i).position).head<2>().norm());
    }
    EXPECT_LT(nearest, 0.02) << "o" << object.id << " is where no true object is";
  }
}

//! grounding, `seed`, from the script's end pose: touching the blue ball, the green ball, then
//! the blue ball again, each as the model believes it. A fingertip that struck or pressed a ball
//! off its top rolled it away (by 5 cm, the second touch of seed 3), and the model, not seeing it
//! go, later took it for a new ball. Each touch must reach its ball with a finger, as the
//! plant's truth tells, and leave it within 5 mm of where it lay.
void TouchTheBallsAndCheckTheyStay(std::uint64_t seed) {
  GroundingTable table(seed);
  const std::int64_t steps_per_tick = WorldModel{}.dt / kControlPeriod;
  const auto touch = [&](const std::string& name) {
    SCOPED_TRACE("seed " + std::to_string(seed) + ", " + name);
    const int ball = table.TrueIndex(name);
    ASSERT_GE(ball, 0);
    const Eigen::Vector3d was = table.truth().object(ball).position;
    const ObjectState believed = table.BelievedNearest(was);
    ASSERT_EQ(believed.properties.shape, Shape::kBall);
    const Tick from = table.world().tick();
    const std::size_t events_before = table.events().size();
    const Answer touched = table.Run(GroundingTable::TouchOf(believed), 3000);
    ASSERT_TRUE(touched.has_value()) << touched.error().message;
    ASSERT_TRUE(touched->succeeded) << touched->reason;
    table.StepFor(100);  // 1 s for anything set rolling to show it
    EXPECT_LT((table.truth().object(ball).position - was).head<2>().norm(), 0.005);
    const auto& contacts = table.truth().contacts();
    EXPECT_TRUE(std::any_of(contacts.begin(), contacts.end(), [&](const PlantContact& contact) {
      return contact.object == ball && contact.part == ContactPart::kFinger && contact.last_step > from * steps_per_tick;
    })) << "no finger touched the ball";
    const auto& events = table.events();
    EXPECT_TRUE(std::any_of(events.begin() + static_cast<std::ptrdiff_t>(events_before), events.end(), [&](const Event& e) {
      return e.type == EventType::kTouched && e.object == believed.id;
    })) << "the model has no touched event";
  };
  touch("blue ball");
  touch("green ball");
  touch("blue ball");
}

TEST(RobotCommandsTouchTest, TouchingARestingBallLeavesItWhereItLay) {
  TouchTheBallsAndCheckTheyStay(3);
  TouchTheBallsAndCheckTheyStay(0);
}

}  // namespace
}  // namespace simrip
