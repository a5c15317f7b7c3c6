#include "query/what_if.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

#include <gtest/gtest.h>

#include "query/episode_clock.hpp"
#include "query/object_views.hpp"
#include "world/world.hpp"

namespace simrip {
namespace {

using Action = WorldChange::Action;

Observation Appear(Shape shape, const Vec3& position) {
  Observation o;
  o.kind = ObservationKind::kAppear;
  o.properties.shape = shape;
  o.properties.radius = 0.03;
  o.properties.size = {0.05, 0.05, 0.05};
  o.properties.mass = shape == Shape::kBall ? 0.1 : 0.2;
  o.properties.color = {shape == Shape::kBall ? "blue" : "red", {}};
  o.position = position;
  return o;
}

//! A live mental model: o1 a ball at x=-0.2 and o2 a block at x=0.1 on the table's x axis,
//! o3 a ball that is removed, left 50 ticks to settle (and fall asleep).
class WhatIfTest : public ::testing::Test {
 protected:
  WhatIfTest() : world_(model_) {
    TickInput first;
    first.observations = {Appear(Shape::kBall, {-0.2, 0.0, 0.03}), Appear(Shape::kBlock, {0.1, 0.0, 0.025}),
                          Appear(Shape::kBall, {0.0, 0.3, 0.03})};
    Step(first);
    Observation remove;
    remove.kind = ObservationKind::kRemove;
    remove.object = 3;
    TickInput second;
    second.observations = {remove};
    Step(second);
    for (int i = 0; i < 48; ++i) Step(TickInput{});
  }

  void Step(const TickInput& input) {
    std::vector<Event> events;
    world_.Step(input, events);
  }

  StateAtTime Now() const {
    const WorldState state = world_.Save();
    return {state.tick, EpisodeClock(model_.dt).SecondsOf(state.tick), state};
  }

  Prediction Predict(const std::vector<WorldChange>& changes, double horizon = 1.0, double step = 0.1) const {
    WhatIf what_if;
    what_if.horizon = horizon;
    what_if.step = step;
    what_if.changes = changes;
    return PredictWhatIf(Now(), model_, what_if).value();
  }

  QueryError Refusal(const std::vector<WorldChange>& changes, double horizon = 1.0, double step = 0.1) const {
    WhatIf what_if;
    what_if.horizon = horizon;
    what_if.step = step;
    what_if.changes = changes;
    const auto prediction = PredictWhatIf(Now(), model_, what_if);
    EXPECT_FALSE(prediction);
    return prediction ? QueryError{QueryError::Code::kInternal, "answered"} : prediction.error();
  }

  WorldModel model_;
  World world_;
};

std::vector<EventAtTime> OfType(const Prediction& prediction, EventType type) {
  std::vector<EventAtTime> chosen;
  std::copy_if(prediction.events.begin(), prediction.events.end(), std::back_inserter(chosen),
               [type](const EventAtTime& e) { return e.event.type == type; });
  return chosen;
}

const PredictedTrack* TrackOf(const Prediction& prediction, ObjectId id) {
  for (const PredictedTrack& track : prediction.tracks) {
    if (track.id == id) return &track;
  }
  return nullptr;
}

TEST_F(WhatIfTest, APushedBallIsPredictedToHitTheBlock) {
  const Prediction pushed = Predict({{Action::kPush, 1, {0.6, 0.0, 0.0}}});
  const auto collided = OfType(pushed, EventType::kCollided);
  ASSERT_FALSE(collided.empty());
  EXPECT_EQ(std::minmax(collided[0].event.object, collided[0].event.other), std::minmax(ObjectId{1}, ObjectId{2}));
  EXPECT_GT(collided[0].t, pushed.t + 0.2);  // 0.245 m between their surfaces
  EXPECT_LT(collided[0].t, pushed.t + 0.6);
  EXPECT_GT(TrackOf(pushed, 2)->samples.back().position[0], 0.102);  // the block was knocked on
  // Left alone, nothing happens.
  const Prediction still = Predict({});
  EXPECT_TRUE(OfType(still, EventType::kCollided).empty());
  EXPECT_NEAR(TrackOf(still, 1)->samples.back().position[0], -0.2, 1e-3);
  EXPECT_NEAR(TrackOf(still, 2)->samples.back().position[0], 0.1, 1e-4);
}

TEST_F(WhatIfTest, ARemovedObjectIsAbsentAndNothingIsInTheWay) {
  const Prediction prediction = Predict({{Action::kRemove, 2, {}}, {Action::kPush, 1, {0.6, 0.0, 0.0}}});
  ASSERT_EQ(prediction.tracks.size(), 1u);
  EXPECT_EQ(prediction.tracks[0].id, 1u);
  EXPECT_TRUE(OfType(prediction, EventType::kCollided).empty());
  const auto gone = OfType(prediction, EventType::kDisappeared);
  ASSERT_EQ(gone.size(), 1u);
  EXPECT_EQ(gone[0].event.object, 2u);
  EXPECT_EQ(gone[0].event.tick, prediction.tick + 1);
  EXPECT_GT(prediction.tracks[0].samples.back().position[0], 0.15);  // rolled on through where o2 was
}

TEST_F(WhatIfTest, AMovedObjectIsWhereItWasPut) {
  const Prediction prediction = Predict({{Action::kMove, 2, {0.3, 0.3, 0.025}}}, 0.5, 0.01);
  const PredictedSample& first = TrackOf(prediction, 2)->samples.front();
  EXPECT_EQ(first.tick, prediction.tick + 1);
  EXPECT_NEAR(first.position[0], 0.3, 1e-3);
  EXPECT_NEAR(first.position[1], 0.3, 1e-3);
  EXPECT_NEAR(TrackOf(prediction, 2)->samples.back().position[2], 0.025, 2e-3);  // resting on the table
}

TEST_F(WhatIfTest, SamplesFollowTheStepAndEndAtTheHorizonInEpisodeTime) {
  const Prediction prediction = Predict({}, 1.05, 0.1);
  EXPECT_EQ(prediction.horizon, 1.05);
  EXPECT_EQ(prediction.step, 0.1);
  EXPECT_EQ(prediction.tick, 50);
  EXPECT_EQ(prediction.t, 0.5);
  ASSERT_EQ(prediction.tracks.size(), 2u);  // o3 was gone at the start
  const auto& samples = prediction.tracks[0].samples;
  ASSERT_EQ(samples.size(), 11u);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(samples[i].tick, 50 + 10 * (i + 1));
  EXPECT_EQ(samples.back().tick, 155);
  EXPECT_EQ(samples.back().t, 1.55);
}

TEST_F(WhatIfTest, WithoutChangesItIsARestoredWorldSteppedWithEmptyInputs) {
  // Start while things move, so the comparison covers rolling and a collision.
  Observation push;
  push.kind = ObservationKind::kUpdate;
  push.object = 1;
  push.velocity = Vec3{0.6, 0.05, 0.0};
  TickInput input;
  input.observations = {push};
  Step(input);
  for (int i = 0; i < 10; ++i) Step(TickInput{});
  const StateAtTime start = Now();
  const Prediction prediction = Predict({}, 1.0, 0.01);

  World replay(model_, start.state);
  const EpisodeClock clock(model_.dt);
  std::vector<Event> events;
  for (int k = 1; k <= 100; ++k) {
    replay.Step(TickInput{}, events);
    const WorldState state = replay.Save();
    for (const PredictedTrack& track : prediction.tracks) {
      const ObjectView view = ViewOf(*state.Find(track.id), clock);
      const PredictedSample& sample = track.samples.at(k - 1);
      ASSERT_EQ(sample.tick, state.tick);
      ASSERT_EQ(sample.position, view.position) << "o" << track.id << " tick " << state.tick;
      ASSERT_EQ(sample.velocity, view.velocity) << "o" << track.id << " tick " << state.tick;
      ASSERT_EQ(sample.status, view.status);
    }
  }
  ASSERT_EQ(prediction.events.size(), events.size());
  for (std::size_t i = 0; i < events.size(); ++i) EXPECT_EQ(prediction.events[i].event, events[i]);
  EXPECT_FALSE(OfType(prediction, EventType::kCollided).empty());
}

TEST_F(WhatIfTest, TheSameRequestTwiceGivesTheSamePrediction) {
  const std::vector<WorldChange> changes = {{Action::kPush, 1, {0.7, 0.02, 0.0}}, {Action::kMove, 2, {0.15, 0.0, 0.03}}};
  const Prediction a = Predict(changes, 2.0, 0.05), b = Predict(changes, 2.0, 0.05);
  EXPECT_EQ(a.tracks, b.tracks);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].event, b.events[i].event);
    EXPECT_EQ(a.events[i].t, b.events[i].t);
  }
  EXPECT_FALSE(OfType(a, EventType::kCollided).empty());
}

TEST_F(WhatIfTest, PredictionsInParallelThreadsEqualTheSequentialOne) {
  // The server's workers answer requests at once; each prediction owns its world.
  const StateAtTime start = Now();
  const WhatIf what_if{1.5, 0.05, {{Action::kPush, 1, {0.7, 0.02, 0.0}}}};
  const Prediction alone = PredictWhatIf(start, model_, what_if).value();
  std::vector<Prediction> parallel(4);
  {
    std::vector<std::jthread> threads;
    for (Prediction& prediction : parallel) {
      threads.emplace_back([&] { prediction = PredictWhatIf(start, model_, what_if).value(); });
    }
  }
  for (const Prediction& prediction : parallel) EXPECT_EQ(prediction.tracks, alone.tracks);
}

TEST_F(WhatIfTest, NeitherTheStartStateNorTheLiveWorldChange) {
  const StateAtTime start = Now();
  const StateAtTime copy = start;
  WhatIf what_if;
  what_if.changes = {{Action::kPush, 1, {0.6, 0.0, 0.0}}, {Action::kRemove, 2, {}}};
  ASSERT_TRUE(PredictWhatIf(start, model_, what_if));
  EXPECT_EQ(start.state, copy.state);
  EXPECT_EQ(world_.Save(), copy.state);
}

TEST_F(WhatIfTest, APushWakesASleepingObjectAndCountsAsASighting) {
  ASSERT_TRUE(Now().state.Find(1)->asleep);
  Observation unseen;
  unseen.kind = ObservationKind::kUnseen;
  unseen.object = 1;
  TickInput input;
  input.observations = {unseen};
  Step(input);
  ASSERT_EQ(Now().state.Find(1)->status, ObjectStatus::kOutOfView);
  const Prediction prediction = Predict({{Action::kPush, 1, {0.0, 0.3, 0.0}}});
  EXPECT_GT(TrackOf(prediction, 1)->samples.back().position[1], 0.1);
  EXPECT_EQ(TrackOf(prediction, 1)->samples.front().status, ObjectStatus::kVisible);
  const auto entered = OfType(prediction, EventType::kEnteredView);
  ASSERT_EQ(entered.size(), 1u);
  EXPECT_EQ(entered[0].event.tick, prediction.tick + 1);
  // An object not changed keeps its status.
  EXPECT_EQ(Predict({}).tracks[0].samples.back().status, ObjectStatus::kOutOfView);
}

TEST_F(WhatIfTest, ChangesBecomeTheFirstTicksObservations) {
  const TickInput input =
      ChangesAsInput({{Action::kRemove, 3, {}}, {Action::kMove, 2, {0.1, 0.2, 0.3}}, {Action::kPush, 1, {1.0, 0.0, 0.0}}});
  ASSERT_EQ(input.observations.size(), 3u);
  EXPECT_FALSE(input.robot);
  EXPECT_FALSE(input.user_head);
  EXPECT_EQ(input.observations[0].kind, ObservationKind::kRemove);
  EXPECT_EQ(input.observations[0].object, 3u);
  EXPECT_EQ(input.observations[1].kind, ObservationKind::kUpdate);
  EXPECT_EQ(input.observations[1].position, (Vec3{0.1, 0.2, 0.3}));
  EXPECT_FALSE(input.observations[1].velocity);
  EXPECT_EQ(input.observations[2].velocity, (Vec3{1.0, 0.0, 0.0}));
  EXPECT_FALSE(input.observations[2].position);
}

TEST_F(WhatIfTest, RefusesHorizonsAndStepsOutOfBounds) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double horizon : {0.0, -1.0, 30.01, nan, inf}) {
    const QueryError error = Refusal({}, horizon);
    EXPECT_EQ(error.code, QueryError::Code::kBadRequest) << horizon;
    EXPECT_NE(error.message.find("30.00"), std::string::npos) << error.message;
  }
  for (double step : {0.0, -0.1, nan, inf}) EXPECT_EQ(Refusal({}, 1.0, step).code, QueryError::Code::kBadRequest);
  EXPECT_EQ(Predict({}, 30.0, 10.0).tracks[0].samples.size(), 3u);
  const Prediction once = Predict({}, 2.0, 1e300);
  EXPECT_EQ(once.step, 2.0);
  ASSERT_EQ(once.tracks[0].samples.size(), 1u);
  EXPECT_EQ(once.tracks[0].samples[0].tick, once.tick + 200);
  EXPECT_EQ(Predict({}, 0.001, 0.1).horizon, 0.01);  // at least one tick
}

TEST_F(WhatIfTest, RefusesTooManyChangesAndTooMuchWork) {
  const std::vector<WorldChange> pushes(kMaxWhatIfChanges, {Action::kPush, 1, {0.1, 0.0, 0.0}});
  EXPECT_EQ(Predict(pushes, 0.1).tracks.size(), 2u);
  std::vector<WorldChange> more = pushes;
  more.push_back(pushes.back());
  EXPECT_NE(Refusal(more).message.find("limit of 64"), std::string::npos);

  TickInput crowd;
  for (int i = 0; i < 70; ++i) crowd.observations.push_back(Appear(Shape::kBall, {-0.4 + 0.1 * (i % 9), -0.5 + 0.1 * (i / 9), 0.03}));
  Step(crowd);
  const QueryError error = Refusal({}, 30.0);  // 3000 ticks of 72 objects
  EXPECT_EQ(error.code, QueryError::Code::kBadRequest);
  EXPECT_NE(error.message.find("limit of 200000"), std::string::npos) << error.message;
  EXPECT_TRUE(PredictWhatIf(Now(), model_, WhatIf{0.5, 0.1, {}}));
  // 72 objects sampled every tick for 14 s: within the work bound, past the samples bound.
  const QueryError samples = Refusal({}, 14.0, 0.01);
  EXPECT_NE(samples.message.find("100872 samples, more than the limit of 100000"), std::string::npos)
      << samples.message;
}

TEST_F(WhatIfTest, RefusesChangesToObjectsThatAreNotThere) {
  const QueryError unknown = Refusal({{Action::kPush, 9, {0.1, 0.0, 0.0}}});
  EXPECT_EQ(unknown.code, QueryError::Code::kUnknownObject);
  EXPECT_NE(unknown.message.find("o9 is not in the model at t=0.50"), std::string::npos) << unknown.message;
  const QueryError gone = Refusal({{Action::kMove, 3, {0.0, 0.0, 0.03}}});
  EXPECT_EQ(gone.code, QueryError::Code::kBadRequest);
  EXPECT_NE(gone.message.find("o3 is gone at t=0.50"), std::string::npos) << gone.message;
  const QueryError removed = Refusal({{Action::kRemove, 1, {}}, {Action::kPush, 1, {0.1, 0.0, 0.0}}});
  EXPECT_EQ(removed.code, QueryError::Code::kBadRequest);
  EXPECT_NE(removed.message.find("changes[1] would push o1, which an earlier change removes"), std::string::npos)
      << removed.message;
}

TEST_F(WhatIfTest, RefusesValuesThatAreNotFiniteOrBeyondTheirBounds) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const WorldChange& change : {WorldChange{Action::kMove, 1, {nan, 0.0, 0.0}}, WorldChange{Action::kPush, 1, {0.0, inf, 0.0}},
                                    WorldChange{Action::kMove, 1, {0.0, -10.5, 0.0}}, WorldChange{Action::kPush, 1, {15.0, 15.0, 0.0}}}) {
    const QueryError error = Refusal({{Action::kPush, 2, {0.1, 0.0, 0.0}}, change});
    EXPECT_EQ(error.code, QueryError::Code::kBadRequest);
    EXPECT_NE(error.message.find("changes[1]"), std::string::npos) << error.message;
  }
}

}  // namespace
}  // namespace simrip
