#include "world/codec.hpp"

#include <gtest/gtest.h>

#include "tests/world/run_scenario.hpp"

namespace simrip {
namespace {

TEST(CodecTest, StateRoundTripsBitForBit) {
  const auto run = testing::RunScenario("reference", 3, 120);
  const auto state = DecodeState(run.states.back());
  ASSERT_TRUE(state.has_value()) << state.error();
  EXPECT_EQ(state->objects.size(), 20u);
  EXPECT_EQ(EncodeState(*state), run.states.back());
}

TEST(CodecTest, InputRoundTripsEveryObservationKind) {
  TickInput input;
  input.robot = RobotReading{};
  input.robot->joints[3] = 0.25f;
  input.user_head = Vec3{0.7, -0.1, 0.3};
  Observation appear;
  appear.kind = ObservationKind::kAppear;
  appear.properties = {Shape::kBlock, 0.0, {0.05, 0.06, 0.07}, {"blue", {1, 2, 3}}, 0.4};
  appear.position = Vec3{0.1, 0.2, 0.03};
  Observation update;
  update.object = 4;
  update.velocity = Vec3{0.0, 1.0, 0.0};
  Observation unseen;
  unseen.kind = ObservationKind::kUnseen;
  unseen.object = 5;
  unseen.unseen_status = ObjectStatus::kOccluded;
  unseen.position = Vec3{0.1, -0.2, 0.03};  // inferred: carried by the user's hand
  unseen.by_hand = true;
  Observation remove;
  remove.kind = ObservationKind::kRemove;
  remove.object = 6;
  input.observations = {appear, update, unseen, remove};
  input.acts = {{RobotActKind::kWeighed, 4, 0.1875}, {RobotActKind::kReleased, 4, 0.0}};
  const auto decoded = DecodeInput(EncodeInput(input));
  ASSERT_TRUE(decoded.has_value()) << decoded.error();
  EXPECT_EQ(*decoded, input);
}

TEST(CodecTest, AWeighedObjectsWeightAndTheHeldObjectRoundTrip) {
  const auto run = testing::RunScenario("reference", 3, 20);
  WorldState state = DecodeState(run.states.back()).value();
  ASSERT_GE(state.objects.size(), 2u);
  state.objects[1].weight = 0.2125;
  state.held = state.objects[1].id;
  const auto decoded = DecodeState(EncodeState(state));
  ASSERT_TRUE(decoded.has_value()) << decoded.error();
  EXPECT_EQ(*decoded, state);
  EXPECT_FALSE(decoded->objects[0].weight.has_value());
}

TEST(CodecTest, AnUnknownRobotActIsRejected) {
  TickInput input;
  input.acts = {{RobotActKind::kTouched, 1, 0.0}};
  Bytes bytes = EncodeInput(input);
  bytes[bytes.size() - 1 - sizeof(double) - sizeof(ObjectId)] = 7;  // the act's kind
  EXPECT_FALSE(DecodeInput(bytes).has_value());
}

TEST(CodecTest, ModelRoundTrips) {
  WorldModel model;
  model.dt = std::chrono::milliseconds(5);
  model.friction = 0.9;
  for (const bool exact : {true, false}) {
    for (const bool wake : {true, false}) {
      model.exact_step_on_contact = exact;
      model.wake_touched_sleepers = wake;
      const auto decoded = DecodeModel(EncodeModel(model));
      ASSERT_TRUE(decoded.has_value()) << decoded.error();
      EXPECT_EQ(*decoded, model);
    }
  }
}

TEST(CodecTest, ModelsOfEarlierFormatsReadWithoutTheLaterBehaviours) {
  // Episodes recorded before steps with touching objects were exact (format 2), or before
  // touched sleepers were woken with their contacts (format 3), re-simulate as they ran.
  WorldModel model;
  model.friction = 0.9;
  const Bytes current = EncodeModel(model);
  Bytes format3 = current;
  format3[0] = 3;
  format3.pop_back();  // format 3 ends before the waking flag
  Bytes format2 = format3;
  format2[0] = 2;
  format2.pop_back();  // and format 2 before the exact-step flag
  const auto decoded3 = DecodeModel(format3);
  ASSERT_TRUE(decoded3.has_value()) << decoded3.error();
  EXPECT_TRUE(decoded3->exact_step_on_contact);
  EXPECT_FALSE(decoded3->wake_touched_sleepers);
  const auto decoded2 = DecodeModel(format2);
  ASSERT_TRUE(decoded2.has_value()) << decoded2.error();
  EXPECT_FALSE(decoded2->exact_step_on_contact);
  EXPECT_FALSE(decoded2->wake_touched_sleepers);
  EXPECT_DOUBLE_EQ(decoded2->friction, 0.9);
  model.exact_step_on_contact = false;
  model.wake_touched_sleepers = false;
  EXPECT_EQ(*decoded2, model);
  format3[0] = 4;  // the current format needs both flags
  EXPECT_FALSE(DecodeModel(format3).has_value());
  format2[0] = 3;
  EXPECT_FALSE(DecodeModel(format2).has_value());
}

TEST(CodecTest, TruncatedOrPaddedBytesAreRejected) {
  const auto run = testing::RunScenario("bounce", 1, 5);
  Bytes state = run.states.back();
  for (std::size_t cut : {std::size_t{0}, std::size_t{1}, state.size() / 2, state.size() - 1}) {
    Bytes truncated(state.begin(), state.begin() + static_cast<std::ptrdiff_t>(cut));
    EXPECT_FALSE(DecodeState(truncated).has_value()) << cut;
  }
  state.push_back(0);
  EXPECT_FALSE(DecodeState(state).has_value());
  Bytes input = EncodeInput(run.inputs.front());
  input.pop_back();
  EXPECT_FALSE(DecodeInput(input).has_value());
}

TEST(CodecTest, HostileCountsDoNotAllocate) {
  // Format byte, then an object count of 2^32-1 with nothing behind it.
  Bytes hostile = {1};
  hostile.resize(1 + 8 + 8 + 4, 0);
  for (int i = 0; i < 4; ++i) hostile.push_back(0xff);
  EXPECT_FALSE(DecodeState(hostile).has_value());
}

TEST(CodecTest, AnotherFormatSaysWhatToDo) {
  Bytes model = EncodeModel(WorldModel{});
  model[0] = 99;
  const auto decoded = DecodeModel(model);
  ASSERT_FALSE(decoded.has_value());
  EXPECT_NE(decoded.error().find("format 99"), std::string::npos) << decoded.error();
  EXPECT_NE(decoded.error().find("another version"), std::string::npos) << decoded.error();
}

TEST(CodecTest, ModelWithZeroTickIsRejected) {
  WorldModel model;
  model.dt = std::chrono::nanoseconds(0);
  EXPECT_FALSE(DecodeModel(EncodeModel(model)).has_value());
}

}  // namespace
}  // namespace simrip
