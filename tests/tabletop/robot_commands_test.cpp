// SimRip — clients' commands carried out by the plant's robot mid-recording: the targets come
// from the mental model, the result is checked against the plant's truth, what the robot did
// lands in the episode (events, the weight), and a replay of the stored episode reproduces it.
#include "tabletop/robot_commands.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <map>
#include <optional>

#include <gtest/gtest.h>

#include "tabletop/scenario_registry.hpp"
#include "plant/truth_log.hpp"
#include "query/episode_queries.hpp"
#include "query/state_reconstructor.hpp"
#include "tabletop/tabletop_source.hpp"
#include "tests/recorded_episode.hpp"
#include "world/world.hpp"

namespace simrip {
namespace {

using Answer = std::expected<CommandOutcome, CommandRefusal>;

Eigen::Vector3d ToEigen(const Vec3& v) { return {v[0], v[1], v[2]}; }

//! The weigh scenario (two look-alike 5 cm blocks, 0.1 and 0.2 kg) recorded with its plant in
//! step, so the truth beside each tick is that tick's; clients post commands from threads.
class RobotCommandsTest : public ::testing::Test {
 protected:
  static constexpr std::uint64_t kSeed = 5;
  static constexpr Tick kMaxTicks = 12000;  //!< a bound on the recording, never reached when all goes well

  RobotCommandsTest()
      : source_(MakeTabletopScenario("weigh", kSeed), kSeed, model_, {}, TabletopOptions{{}, false}, &commands_) {
    RecordingPlan plan;
    plan.scenario = "weigh";
    plan.seed = kSeed;
    writer_ = std::move(EpisodeWriter::Create(path_.path(), MetaFor(plan)).value());
    recorder_ = std::make_unique<Recorder>(model_, *writer_, RecorderOptions{});
    states_.push_back(EncodeState(recorder_->world().Save()));
  }

  //! One tick: the plant's steps, then the model's; `each` sees the plant in step after it.
  void Step() {
    const Tick tick = recorder_->world().tick() + 1;
    ASSERT_LE(tick, kMaxTicks);
    ASSERT_TRUE(recorder_->Step(source_.InputFor(tick, recorder_->world())).has_value());
    states_.push_back(EncodeState(recorder_->world().Save()));
  }

  //! Steps until `until` holds.
  template <typename Until>
  void StepUntil(Until until) {
    while (!until() && !HasFatalFailure()) Step();
  }

  //! Posts `command` from a client thread and records until the robot answers.
  template <typename During>
  Answer RunAndRecord(const RobotCommand& command, During during) {
    std::future<Answer> answer = std::async(std::launch::async, [&] { return commands_.Run(command); });
    StepUntil([&] {
      during();
      return answer.wait_for(std::chrono::milliseconds(0)) == std::future_status::ready;
    });
    if (HasFatalFailure()) commands_.Close();  // so a failed recording does not leave the client waiting
    return answer.get();
  }

  //! The model's belief about the object nearest `near`, as the endpoint would resolve it.
  CommandTarget Believed(const Eigen::Vector3d& near) const {
    const WorldState belief = recorder_->world().Save();
    const ObjectState* best = nullptr;
    for (const ObjectState& object : belief.objects) {
      if (best == nullptr || (ToEigen(object.body.position) - near).norm() < (ToEigen(best->body.position) - near).norm()) {
        best = &object;
      }
    }
    EXPECT_NE(best, nullptr);
    if (best == nullptr) return {};
    const ObjectProperties& p = best->properties;
    const Vec3 size = p.shape == Shape::kBall ? Vec3{2 * p.radius, 2 * p.radius, 2 * p.radius} : p.size;
    return {best->id, best->body.position, size};
  }

  //! The true object nearest `near`.
  int TrueNearest(const Eigen::Vector3d& near) const {
    const PlantTruth truth(source_.scenario().plant());
    int best = 0;
    for (int i = 1; i < truth.object_count(); ++i) {
      if ((truth.object(i).position - near).norm() < (truth.object(best).position - near).norm()) best = i;
    }
    return best;
  }

  //! Once the scenario is idle, grasps the block the model believes nearest `near`; the
  //! command it posted.
  RobotCommand GraspTheBlockAt(const Eigen::Vector3d& near) {
    StepUntil([&] { return source_.Idle(); });
    RobotCommand grasp;
    grasp.action = CommandAction::kGrasp;
    grasp.object = Believed(near);
    const Answer grasped = RunAndRecord(grasp, [] {});
    EXPECT_TRUE(grasped.has_value() && grasped->succeeded);
    return grasp;
  }

  void Finish() {
    ASSERT_TRUE(recorder_->Finish().has_value());
    writer_.reset();
  }

  testing::TempEpisodePath path_{"robot-commands"};
  const WorldModel model_{};
  RobotCommands commands_;
  TabletopSource source_;
  std::unique_ptr<EpisodeWriter> writer_;
  std::unique_ptr<Recorder> recorder_;
  std::vector<Bytes> states_;  //!< states_[t]: the live model at tick t
};

TEST_F(RobotCommandsTest, TouchAndWeighAsTheModelBelievesLandInTheEpisodeAndReplayExactly) {
  RobotCommand look;
  look.action = CommandAction::kLookAt;
  look.point = Vec3{0.0, 0.0, 0.0};
  // The scenario's script weighs both blocks first: the robot is not the client's meanwhile.
  StepUntil([&] { return recorder_->world().tick() >= 20; });
  const Answer early = RunAndRecord(look, [] {});
  ASSERT_FALSE(early.has_value());
  EXPECT_EQ(early.error().code, "robot_busy");
  EXPECT_EQ(early.error().status, 409);
  StepUntil([&] { return source_.Idle(); });
  const Tick script_done = recorder_->world().tick();

  // Putting down needs something in the gripper: refused before the robot moves.
  RobotCommand put;
  put.action = CommandAction::kPut;
  put.point = Vec3{0.0, 0.0, 0.0};
  const Answer nothing = RunAndRecord(put, [] {});
  ASSERT_FALSE(nothing.has_value());
  EXPECT_EQ(nothing.error().code, "not_holding");
  // Nor is anything touched, grasped or weighed that another object lies on, as the model
  // believes: the fingers would come down on that one.
  for (const CommandAction action : {CommandAction::kTouch, CommandAction::kGrasp, CommandAction::kWeigh}) {
    RobotCommand under;
    under.action = action;
    under.object = Believed({-0.15, 0.12, 0.025});
    const Vec3& below = under.object->centre;
    under.nearby = {CommandTarget{99, {below[0] + 0.01, below[1] - 0.01, 0.065}, {0.03, 0.03, 0.03}},
                    CommandTarget{98, {below[0] + 0.06, below[1], 0.015}, {0.03, 0.03, 0.03}}};
    const Answer covered = RunAndRecord(under, [] {});
    ASSERT_FALSE(covered.has_value()) << ActionName(action);
    EXPECT_EQ(covered.error().code, "object_covered");
    EXPECT_EQ(covered.error().message, "o99 lies on " + FormatObjectId(under.object->id) + "; take it off first");
  }

  // touch: the fingertips come down onto the true top of the block the model believes there.
  RobotCommand touch;
  touch.action = CommandAction::kTouch;
  touch.object = Believed({-0.15, 0.12, 0.025});
  const int touched_truth = TrueNearest(ToEigen(touch.object->centre));
  const ArmModel& arm = source_.scenario().plant().config().arm;
  double closest = 1e9;
  const Answer touched = RunAndRecord(touch, [&] {
    const PlantTruth truth(source_.scenario().plant());
    const Eigen::Vector3d tips = truth.grasp_point() + truth.head_pose().linear().col(2) * (arm.gripper.finger_size.z() / 2.0);
    const Eigen::Vector3d top = truth.object(touched_truth).position +
                                Eigen::Vector3d(0, 0, truth.object_spec(touched_truth).size.z() / 2.0);
    closest = std::min(closest, (tips - top).norm());
  });
  ASSERT_TRUE(touched.has_value()) << touched.error().message;
  ASSERT_TRUE(touched->succeeded) << touched->reason;
  std::printf("touch: fingertips came within %.4f m of the true top, in %.2f s\n", closest,
              touched->t_end - touched->t_start);
  EXPECT_LT(closest, 0.02);
  EXPECT_EQ(touched->object, touch.object->id);
  EXPECT_GT(touched->t_end, touched->t_start);
  EXPECT_GT(touched->t_start, script_done * model_.dt_seconds() - 0.1);

  // weigh the other block; a second client meanwhile finds the robot busy.
  RobotCommand weigh;
  weigh.action = CommandAction::kWeigh;
  weigh.object = Believed({-0.15, -0.12, 0.025});
  ASSERT_NE(weigh.object->id, touch.object->id);
  const int weighed_truth = TrueNearest(ToEigen(weigh.object->centre));
  std::optional<Answer> second;
  const Answer weighed = RunAndRecord(weigh, [&] {
    if (second || !source_.scenario().robot_busy()) return;
    second = commands_.Run(touch);  // answers at once: one command at a time
  });
  ASSERT_TRUE(second.has_value());
  ASSERT_FALSE(second->has_value());
  EXPECT_EQ(second->error().code, "robot_busy");
  ASSERT_TRUE(weighed.has_value()) << weighed.error().message;
  ASSERT_TRUE(weighed->succeeded) << weighed->reason;
  ASSERT_TRUE(weighed->weight.has_value());
  const double mass = PlantTruth(source_.scenario().plant()).object_spec(weighed_truth).mass;
  std::printf("weigh: read %.4f ± %.4f kg, true %.3f kg, in %.2f s\n", weighed->weight->value, weighed->weight->spread,
              mass, weighed->t_end - weighed->t_start);
  EXPECT_NEAR(weighed->weight->value, mass, 0.15 * mass);

  // The model holds the reading from the tick the answer names; before it, the scene's own
  // weighing of that block (its script weighs both, through the same command path).
  const WorldState at_answer = DecodeState(states_.at(weighed->tick)).value();
  ASSERT_NE(at_answer.Find(weigh.object->id), nullptr);
  EXPECT_EQ(at_answer.Find(weigh.object->id)->weight, weighed->weight->value);
  const auto scripted_weight = DecodeState(states_.at(weighed->tick - 1)).value().Find(weigh.object->id)->weight;
  ASSERT_TRUE(scripted_weight.has_value()) << "the scene's weighing reached the model";
  EXPECT_NE(*scripted_weight, weighed->weight->value);
  StepUntil([&] { return recorder_->world().tick() % 100 == 0; });
  Finish();

  auto queries = EpisodeQueries::Open(path_.path()).value();
  const ObjectAtTime object = queries->ObjectAt(weigh.object->id, TimeSpec::Latest()).value();
  EXPECT_EQ(object.tick % 10, 0) << "the latest tick is on the track grid, where track rows answer";
  EXPECT_EQ(object.object.weight, weighed->weight->value);
  EXPECT_TRUE(queries->ObjectAt(touch.object->id, TimeSpec::Latest()).value().object.weight.has_value())
      << "the touched block keeps the scene's reading";
  // Before the client's weighing the model knew the scene's reading: the past stays as it was.
  const Tick before = (weighed->tick - 1) / 10 * 10;
  EXPECT_EQ(queries->ObjectAt(weigh.object->id, TimeSpec::At(before * model_.dt_seconds())).value().object.weight,
            scripted_weight);
  const WorldView world = queries->WorldAt(TimeSpec::Latest()).value();
  const auto in_world = std::find_if(world.objects.begin(), world.objects.end(),
                                     [&](const ObjectView& o) { return o.id == weigh.object->id; });
  ASSERT_NE(in_world, world.objects.end());
  EXPECT_EQ(in_world->weight, weighed->weight->value);
  const auto events_of = [&](EventType type) {
    return queries->Events(TimeSpec::At(0.0), TimeSpec::Latest(), type, std::nullopt).value();
  };
  const auto weighings = events_of(EventType::kWeighed);
  // The scene's two weighings, one per block, all before the script was done, then the client's.
  ASSERT_EQ(weighings.size(), 3u);
  EXPECT_NE(weighings[0].event.object, weighings[1].event.object);
  EXPECT_LE(weighings[1].event.tick, script_done);
  EXPECT_EQ(weighings[2].event.object, weigh.object->id);
  EXPECT_EQ(weighings[2].event.tick, weighed->tick);
  const auto touches = events_of(EventType::kTouched);
  ASSERT_EQ(touches.size(), 1u);
  EXPECT_EQ(touches[0].event.object, touch.object->id);
  EXPECT_EQ(touches[0].event.tick, touched->tick);
  // Each weighing holds its block in the model from the fingers' closing (it leaves its place
  // long before the reading) until they open to put it back.
  const auto grasps = events_of(EventType::kGrasped);
  const auto releases = events_of(EventType::kReleased);
  ASSERT_EQ(grasps.size(), weighings.size());
  ASSERT_EQ(releases.size(), weighings.size());
  for (std::size_t i = 0; i < weighings.size(); ++i) {
    EXPECT_EQ(grasps[i].event.object, weighings[i].event.object) << "weighing " << i;
    EXPECT_EQ(releases[i].event.object, weighings[i].event.object) << "weighing " << i;
    EXPECT_LT(grasps[i].event.tick, releases[i].event.tick) << "weighing " << i;
    EXPECT_LE(releases[i].event.tick, weighings[i].event.tick) << "weighing " << i;
  }
  EXPECT_FALSE(world.robot && world.robot->holding.has_value()) << "weigh puts the block back: nothing stays held";

  // A replay of the stored inputs gives the live states back, bit for bit, acts included.
  StateReconstructor replay(std::move(EpisodeReader::Open(path_.path()).value()), model_);
  for (Tick tick : {touched->tick - 1, touched->tick, weighed->tick - 1, weighed->tick, weighed->tick + 1,
                    static_cast<Tick>(states_.size()) - 1}) {
    ASSERT_EQ(EncodeState(replay.StateAt(tick)), states_.at(tick)) << "tick " << tick;
  }
}

TEST_F(RobotCommandsTest, WhatTheRobotHoldsIsInTheModelFromItsGraspUntilItsRelease) {
  StepUntil([&] { return source_.Idle(); });
  RobotCommand grasp;
  grasp.action = CommandAction::kGrasp;
  grasp.object = Believed({-0.15, 0.12, 0.025});
  const int grasped_truth = TrueNearest(ToEigen(grasp.object->centre));
  const double rest_z = PlantTruth(source_.scenario().plant()).object(grasped_truth).position.z();
  const Answer grasped = RunAndRecord(grasp, [] {});
  ASSERT_TRUE(grasped.has_value()) << grasped.error().message;
  ASSERT_TRUE(grasped->succeeded) << grasped->reason;
  RobotCommand lift;
  lift.action = CommandAction::kLift;
  const Answer lifted = RunAndRecord(lift, [] {});
  ASSERT_TRUE(lifted.has_value()) << lifted.error().message;
  ASSERT_TRUE(lifted->succeeded) << lifted->reason;
  // The plant's truth: the block really is up in the gripper.
  EXPECT_GT(PlantTruth(source_.scenario().plant()).object(grasped_truth).position.z(), rest_z + 0.05);
  RobotCommand release;
  release.action = CommandAction::kRelease;
  const Answer released = RunAndRecord(release, [] {});
  ASSERT_TRUE(released.has_value()) << released.error().message;
  ASSERT_TRUE(released->succeeded) << released->reason;
  // Let go where the fingers opened, before the look that ends the release took the hand away:
  // the model has the block where the plant does.
  const WorldState belief = recorder_->world().Save();
  const auto believed = std::find_if(belief.objects.begin(), belief.objects.end(),
                                     [&](const ObjectState& o) { return o.id == grasp.object->id; });
  ASSERT_NE(believed, belief.objects.end());
  const Eigen::Vector3d truly = PlantTruth(source_.scenario().plant()).object(grasped_truth).position;
  EXPECT_LT((ToEigen(believed->body.position) - truly).norm(), 0.02) << "believed " << ToEigen(believed->body.position).transpose()
                                                                       << ", truly " << truly.transpose();
  StepUntil([&] { return recorder_->world().tick() % 100 == 0; });
  Finish();

  // "What was the robot holding at t", asked of the stored episode at the ticks the answers name.
  auto queries = EpisodeQueries::Open(path_.path()).value();
  const auto holding = [&](Tick tick) { return queries->WorldAt(TimeSpec::At(tick * model_.dt_seconds())).value().robot->holding; };
  EXPECT_FALSE(holding(grasped->tick - 1).has_value());
  EXPECT_EQ(holding(grasped->tick), grasp.object->id);
  EXPECT_EQ(holding(lifted->tick), grasp.object->id);
  // Since the grasp: the scene's script weighed this block before, holding it a while too.
  const TimeSpec since = TimeSpec::At(grasped->tick * model_.dt_seconds());
  const auto releases = queries->Events(since, TimeSpec::Latest(), EventType::kReleased, grasp.object->id).value();
  ASSERT_EQ(releases.size(), 1u);
  const Tick let_go = releases[0].event.tick;
  EXPECT_LT(let_go, released->tick) << "the fingers open before the release's closing look";
  EXPECT_EQ(holding(let_go - 1), grasp.object->id);
  EXPECT_FALSE(holding(let_go).has_value());
  const auto grasps = queries->Events(since, TimeSpec::Latest(), EventType::kGrasped, grasp.object->id).value();
  ASSERT_EQ(grasps.size(), 1u);
  EXPECT_EQ(grasps[0].event.tick, grasped->tick);
}

TEST_F(RobotCommandsTest, PutNextToSetsTheObjectDownBesideTheOtherWithoutTouchingIt) {
  const RobotCommand grasp = GraspTheBlockAt({-0.15, 0.12, 0.025});
  const int held = TrueNearest(ToEigen(grasp.object->centre));
  RobotCommand put;
  put.action = CommandAction::kPut;
  put.placement = Placement::kNextTo;
  put.reference = Believed({-0.15, -0.12, 0.025});
  const int other = TrueNearest(ToEigen(put.reference->centre));
  ASSERT_NE(other, held);
  const std::int64_t from_step = source_.scenario().step_count();
  const Answer placed = RunAndRecord(put, [] {});
  ASSERT_TRUE(placed.has_value()) << placed.error().message;
  ASSERT_TRUE(placed->succeeded) << placed->reason;
  const PlantTruth truth(source_.scenario().plant());
  for (const PlantContact& contact : truth.contacts()) {
    if (contact.last_step < from_step || contact.part == ContactPart::kHand) continue;
    EXPECT_EQ(contact.object, held) << "the " << ContactPartName(contact.part) << " touched the other block";
  }
  // The weigh scenario's blocks are 5 cm cubes: footprints 1 to 3 cm apart, side by side.
  const Eigen::Vector3d a = truth.object(held).position, b = truth.object(other).position;
  const double gap = std::max(std::abs(a.x() - b.x()), std::abs(a.y() - b.y())) - 0.05;
  std::printf("put next to: footprints %.4f m apart, %.4f m off the row\n", gap, std::min(std::abs(a.x() - b.x()), std::abs(a.y() - b.y())));
  EXPECT_GE(gap, 0.01);
  EXPECT_LE(gap, 0.03);
  EXPECT_LT(std::min(std::abs(a.x() - b.x()), std::abs(a.y() - b.y())), 0.01);
  EXPECT_LT(a.z(), 0.03) << "resting on the table";
}

TEST_F(RobotCommandsTest, APlacementWithoutRoomIsRefusedWhereTheRobotStandsAndOneWithRoomLandsWhereItSays) {
  const RobotCommand grasp = GraspTheBlockAt({-0.15, 0.12, 0.025});
  const int held = TrueNearest(ToEigen(grasp.object->centre));
  RobotCommand put;
  put.action = CommandAction::kPut;
  put.object = grasp.object;
  put.reference = Believed({-0.15, -0.12, 0.025});
  const int other = TrueNearest(ToEigen(put.reference->centre));

  // Refused before the arm moves: a ball to put on, and a side another object takes.
  const Eigen::Vector3d before = PlantTruth(source_.scenario().plant()).grasp_point();
  RobotCommand on_ball = put;
  on_ball.placement = Placement::kOn;
  on_ball.reference->round = true;
  const Answer refused_ball = RunAndRecord(on_ball, [] {});
  ASSERT_FALSE(refused_ball.has_value());
  EXPECT_EQ(refused_ball.error().code, "cannot_place");
  EXPECT_EQ(refused_ball.error().message, FormatObjectId(on_ball.reference->id) + " is a ball: nothing stays on top of it");
  RobotCommand crowded = put;
  crowded.placement = Placement::kLeftOf;  // the robot's left of the -y block: toward +y
  CommandTarget blocker = *put.reference;
  blocker.id = 99;
  blocker.centre[1] += 0.07;
  crowded.nearby = {blocker};
  const Answer refused_side = RunAndRecord(crowded, [] {});
  ASSERT_FALSE(refused_side.has_value());
  EXPECT_NE(refused_side.error().message.find("no room left of " + FormatObjectId(put.reference->id) + " as the robot sees it: o99"),
            std::string::npos)
      << refused_side.error().message;
  EXPECT_LT((PlantTruth(source_.scenario().plant()).grasp_point() - before).norm(), 0.01) << "the arm stayed";
  ASSERT_TRUE(source_.scenario().robot_holding()) << "and still holds its block";

  // With room: left of it as the robot sees it, the footprints 1 to 3 cm apart.
  put.placement = Placement::kLeftOf;
  const Answer placed = RunAndRecord(put, [] {});
  ASSERT_TRUE(placed.has_value()) << placed.error().message;
  ASSERT_TRUE(placed->succeeded) << placed->reason;
  const PlantTruth truth(source_.scenario().plant());
  const Eigen::Vector2d a = truth.object(held).position.head<2>(), b = truth.object(other).position.head<2>();
  const Eigen::Vector2d gaze = (b - ArmModel::Ripley().base.head<2>()).normalized();
  const Eigen::Vector2d left(-gaze.y(), gaze.x());
  EXPECT_GT((a - b).normalized().dot(left), 0.8) << "on the robot's left of it";
  const double gap = (a - b).dot(left) - 0.05;  // 5 cm cubes, side by side along the robot's left
  EXPECT_GE(gap, 0.008);
  EXPECT_LE(gap, 0.03);
}

TEST_F(RobotCommandsTest, ASlowTouchTakesLongerAndAFastOneShorterAndSlowAndFastWeighingsReadTheMass) {
  StepUntil([&] { return source_.Idle(); });
  const auto run = [&](const RobotCommand& command) {
    const Answer answer = RunAndRecord(command, [] {});
    EXPECT_TRUE(answer.has_value()) << answer.error().message;
    if (!answer) return CommandOutcome{};
    EXPECT_TRUE(answer->succeeded) << ActionName(command.action) << " " << MannerName(command.manner) << ": "
                                   << answer->reason;
    return *answer;
  };
  // Each touch starts from the same gaze, so the manner alone sets its duration.
  std::map<Manner, double> touch_seconds;
  RobotCommand look;
  look.action = CommandAction::kLookAt;
  look.point = Vec3{0.0, 0.0, 0.0};
  for (const Manner manner : {Manner::kNormal, Manner::kSlow, Manner::kFast}) {
    run(look);
    RobotCommand touch;
    touch.action = CommandAction::kTouch;
    touch.manner = manner;
    touch.object = Believed({-0.15, 0.12, 0.025});
    const CommandOutcome touched = run(touch);
    touch_seconds[manner] = touched.t_end - touched.t_start;
    std::printf("touch %s: %.3f s\n", std::string(MannerName(manner)).c_str(), touch_seconds[manner]);
  }
  EXPECT_GT(touch_seconds[Manner::kSlow], touch_seconds[Manner::kNormal]);
  EXPECT_LT(touch_seconds[Manner::kFast], touch_seconds[Manner::kNormal]);

  // A slow weighing of one block, then a fast one of the other: each reads its mass as well
  // as a normal one does (a weighed block is set down a little off, so it is not weighed twice).
  run(look);
  for (const auto& [manner, near] : {std::pair(Manner::kSlow, Eigen::Vector3d(-0.15, -0.12, 0.025)),
                                     std::pair(Manner::kFast, Eigen::Vector3d(-0.15, 0.12, 0.025))}) {
    RobotCommand weigh;
    weigh.action = CommandAction::kWeigh;
    weigh.manner = manner;
    weigh.object = Believed(near);
    const double mass = PlantTruth(source_.scenario().plant()).object_spec(TrueNearest(ToEigen(weigh.object->centre))).mass;
    const CommandOutcome weighed = run(weigh);
    ASSERT_TRUE(weighed.weight.has_value()) << MannerName(manner);
    std::printf("weigh %s: read %.4f ± %.4f kg, true %.3f kg, in %.3f s\n", std::string(MannerName(manner)).c_str(),
                weighed.weight->value, weighed.weight->spread, mass, weighed.t_end - weighed.t_start);
    EXPECT_NEAR(weighed.weight->value, mass, 0.15 * mass) << MannerName(manner);
  }

  // The manner changes only the plant's motion: the stored inputs still replay the live model.
  StepUntil([&] { return recorder_->world().tick() % 100 == 0; });
  Finish();
  StateReconstructor replay(std::move(EpisodeReader::Open(path_.path()).value()), model_);
  const Tick last = static_cast<Tick>(states_.size()) - 1;
  ASSERT_EQ(EncodeState(replay.StateAt(last)), states_.at(last));
}

TEST(RobotCommandsRecordingTest, ARecordingWithThePlantRunningAheadCarriesOutACommandPostedMidway) {
  // As `simrip demo` does it: the catalogue's source, the plant on its own thread, the target
  // resolved through the queries over the growing file.
  testing::TempEpisodePath path("robot-commands-ahead");
  RobotCommands commands;
  RecordingPlan plan;
  plan.scenario = "crowd";
  plan.seed = 2;
  plan.ticks = 4000;
  plan.options.commit_period = 10;
  plan.commands = &commands;
  const std::atomic<bool> never{false};
  std::promise<void> started;
  std::future<std::expected<Tick, StoreError>> recording = std::async(std::launch::async, [&] {
    bool announced = false;
    return RecordScenario(plan, path.path(), never, [&](Tick) {
      if (!std::exchange(announced, true)) started.set_value();
    });
  });
  started.get_future().wait();
  auto queries = EpisodeQueries::Open(path.path()).value();
  std::optional<ObjectView> block;
  while (!block && recording.wait_for(std::chrono::milliseconds(20)) != std::future_status::ready) {
    const WorldView world = queries->WorldAt(TimeSpec::Latest()).value();
    for (const ObjectView& object : world.objects) {
      const double reach = std::hypot(object.position[0] + 0.15, object.position[1]);
      if (object.properties.shape == Shape::kBlock && reach < 0.15) block = object;
    }
  }
  ASSERT_TRUE(block.has_value()) << "no block within reach was perceived";
  RobotCommand touch;
  touch.action = CommandAction::kTouch;
  touch.object = CommandTarget{block->id, block->position, block->properties.size};
  const Answer touched = commands.Run(touch);
  ASSERT_TRUE(touched.has_value()) << touched.error().message;
  EXPECT_TRUE(touched->succeeded) << touched->reason;
  ASSERT_TRUE(recording.get().has_value());
  std::filesystem::remove(TruthPathFor(path.path()));
  const auto events = queries->Events(TimeSpec::At(0.0), TimeSpec::Latest(), EventType::kTouched, block->id).value();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].event.tick, touched->tick);
  EXPECT_EQ(commands.Run(touch).error().code, "robot_stopped");
}

TEST(RobotCommandsMailboxTest, AWaitingClientHearsThatTheRobotStoppedWhenTheRecordingEnds) {
  RobotCommands commands;
  RobotCommand look;
  look.action = CommandAction::kLookAt;
  look.point = Vec3{0.0, 0.0, 0.0};
  std::future<Answer> answer = std::async(std::launch::async, [&] { return commands.Run(look); });
  commands.Close();
  const Answer stopped = answer.get();
  ASSERT_FALSE(stopped.has_value());
  EXPECT_EQ(stopped.error().code, "robot_stopped");
  EXPECT_EQ(commands.Run(look).error().code, "robot_stopped");
}

}  // namespace
}  // namespace simrip
