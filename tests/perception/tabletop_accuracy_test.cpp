// SimRip — perception coupled to the mental model, checked against the plant's truth on the
// built-in tabletop scenarios: position error of objects in view, identity (one id per true
// object, no switches, no duplicates), ids kept through occlusion and leaving the view, the
// user's head, and exact replay of a stored tabletop episode. Truth is read here only.
#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <set>

#include <gtest/gtest.h>

#include "query/state_reconstructor.hpp"
#include "schema/episode_store.hpp"
#include "tests/perception/coupled_run.hpp"
#include "tests/recorded_episode.hpp"
#include "world/codec.hpp"

namespace simrip {
namespace {

Eigen::Vector3d ToEigen(const Vec3& v) { return {v[0], v[1], v[2]}; }

//! Each model id's true object: the nearest one when the id was first seen in a sample.
std::map<ObjectId, int> TruthOfIds(const testing::CoupledRun& run) {
  std::map<ObjectId, int> truth_of;
  for (const auto& sample : run.samples) {
    for (const ObjectState& object : sample.belief.objects) {
      if (!truth_of.contains(object.id)) truth_of[object.id] = testing::NearestTruth(sample, object).first;
    }
  }
  return truth_of;
}

double Quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(q * static_cast<double>(values.size() - 1))];
}

// user_moves watches the user, not the table, and sees no object.
const std::vector<std::string> kScenarios{"crowd", "occlusion", "look_around", "weigh", "drag", "roll_out"};

//! The plant object with this name.
int TrueIndex(const testing::CoupledRun& run, const std::string& name) {
  for (std::size_t i = 0; i < run.specs.size(); ++i) {
    if (run.specs[i].name == name) return static_cast<int>(i);
  }
  throw std::invalid_argument("no true object " + name);
}

//! The model's id for a true object (there is one, by TabletopIdentityTest).
ObjectId IdOf(const testing::CoupledRun& run, int truth) {
  for (const auto& [id, t] : TruthOfIds(run)) {
    if (t == truth) return id;
  }
  throw std::invalid_argument("no id for " + run.specs[truth].name);
}

//! How far the true object moved over the samples within `window` ticks of `tick`.
double TrueTravel(const testing::CoupledRun& run, int truth, Tick tick, Tick window) {
  std::optional<Eigen::Vector3d> first;
  double travel = 0.0;
  for (const auto& sample : run.samples) {
    if (sample.tick < tick - window || sample.tick > tick + window) continue;
    const Eigen::Vector3d at = sample.truth[truth].position;
    if (!first) first = at;
    travel = std::max(travel, (at - *first).norm());
  }
  return travel;
}

//! No object starts or stops moving in its first second in view unless the truth shows it
//! moving then: a first sighting is no motion.
void ExpectNoMotionAtFirstSightingsOfStillObjects(const testing::CoupledRun& run,
                                                  const std::map<ObjectId, int>& truth_of) {
  constexpr Tick kFirstSecond = 100;
  constexpr Tick kWindow = 50;      // the truth's travel, 0.5 s either side
  constexpr double kMoved = 0.005;  // m
  std::map<ObjectId, Tick> appeared;
  for (const Event& event : run.events) {
    if (event.type == EventType::kAppeared) appeared.emplace(event.object, event.tick);
    if (event.type != EventType::kStartedMoving && event.type != EventType::kStoppedMoving) continue;
    ASSERT_TRUE(appeared.contains(event.object)) << "o" << event.object << " moved before it appeared";
    if (event.tick - appeared.at(event.object) > kFirstSecond) continue;
    ASSERT_TRUE(truth_of.contains(event.object)) << "o" << event.object << " was never in a sample";
    const int truth = truth_of.at(event.object);
    EXPECT_GT(TrueTravel(run, truth, event.tick, kWindow), kMoved)
        << EventTypeName(event.type) << " of o" << event.object << " (" << run.specs[truth].name << ") at tick "
        << event.tick << ", " << event.tick - appeared.at(event.object) << " ticks after it appeared, still";
  }
}

class TabletopIdentityTest : public ::testing::TestWithParam<std::string> {};

TEST_P(TabletopIdentityTest, EveryTrueObjectSeenGetsOneIdThatNeverSwitchesNorMovesWhenFirstSeen) {
  const auto run = testing::RunCoupled(GetParam(), 1, 12.0);
  const auto truth_of = TruthOfIds(run);
  ASSERT_FALSE(truth_of.empty());
  std::set<int> claimed;
  for (const auto& [id, truth] : truth_of) {
    EXPECT_TRUE(claimed.insert(truth).second) << run.specs[truth].name << " has two ids; o" << id << " is the second";
  }
  for (const auto& sample : run.samples) {
    for (const ObjectState& object : sample.belief.objects) {
      if (object.status != ObjectStatus::kVisible) continue;
      EXPECT_EQ(testing::NearestTruth(sample, object).first, truth_of.at(object.id))
          << "o" << object.id << " switched at tick " << sample.tick;
    }
  }
  // Nothing judged gone: every object in these scenarios stays on the table.
  for (const Event& event : run.events) EXPECT_NE(event.type, EventType::kDisappeared) << "o" << event.object;
  ExpectNoMotionAtFirstSightingsOfStillObjects(run, truth_of);
}

INSTANTIATE_TEST_SUITE_P(BuiltIn, TabletopIdentityTest, ::testing::ValuesIn(kScenarios));

TEST(TabletopFirstSightingTest, TwentyStillTokensOfEachSeedAppearWithoutMotion) {
  for (std::uint64_t seed = 2; seed <= 7; ++seed) {
    SCOPED_TRACE("crowd, seed " + std::to_string(seed));
    const auto run = testing::RunCoupled("crowd", seed, 1.5);
    ASSERT_GE(std::count_if(run.events.begin(), run.events.end(),
                            [](const Event& event) { return event.type == EventType::kAppeared; }),
              8);
    ExpectNoMotionAtFirstSightingsOfStillObjects(run, TruthOfIds(run));
  }
}

TEST(TabletopAccuracyTest, ObjectsInViewStandWithinACentimetreOfTheTruth) {
  std::vector<double> errors;
  for (const std::string& scenario : kScenarios) {
    const auto run = testing::RunCoupled(scenario, 2, 10.0);
    const auto truth_of = TruthOfIds(run);
    for (const auto& sample : run.samples) {
      for (const ObjectState& object : sample.belief.objects) {
        if (object.status != ObjectStatus::kVisible) continue;
        errors.push_back((sample.truth[truth_of.at(object.id)].position - ToEigen(object.body.position)).norm());
      }
    }
  }
  ASSERT_GT(errors.size(), 1000u);
  std::printf("in view: %zu samples, median %.1f mm, p95 %.1f mm, max %.1f mm\n", errors.size(),
              1e3 * Quantile(errors, 0.5), 1e3 * Quantile(errors, 0.95), 1e3 * Quantile(errors, 1.0));
  EXPECT_LE(Quantile(errors, 0.5), 0.01);
  EXPECT_LE(Quantile(errors, 0.95), 0.02);
}

TEST(TabletopAccuracyTest, TheDraggedBallIsTrackedUnderTheHand) {
  const auto run = testing::RunCoupled("drag", 1, 8.0);
  const int ball = TrueIndex(run, "red ball");
  const ObjectId id = IdOf(run, ball);
  std::vector<double> errors;
  for (const auto& sample : run.samples) {
    const ObjectState* object = sample.belief.Find(id);
    if (object == nullptr) continue;
    errors.push_back((sample.truth[ball].position - ToEigen(object->body.position)).norm());
  }
  ASSERT_GT(errors.size(), 70u);
  std::printf("drag: median %.1f mm, p90 %.1f mm, max %.1f mm\n", 1e3 * Quantile(errors, 0.5),
              1e3 * Quantile(errors, 0.9), 1e3 * Quantile(errors, 1.0));
  // The palm hides the ball from 1.2 s to 6.2 s, pulls it 0.36 m and lifts off it.
  EXPECT_LE(Quantile(errors, 1.0), 0.02) << "within 2 cm throughout";
}

TEST(TabletopAccuracyTest, WhatTheUserMovedIsWhatTheirHandCarried) {
  // drag and glance_and_drag: the hand pulls the red ball across the table, once; nothing else
  // is touched. look_around: the user's hand stays at rest.
  for (const std::string scenario : {"drag", "glance_and_drag", "look_around"}) {
    SCOPED_TRACE(scenario);
    const auto run = testing::RunCoupled(scenario, 1, scenario == "look_around" ? 11.0 : 10.0);
    std::vector<ObjectId> moved;
    for (const Event& event : run.events) {
      if (event.type == EventType::kMovedByUser) moved.push_back(event.object);
    }
    if (scenario == "look_around") {
      EXPECT_TRUE(moved.empty()) << moved.size() << " moved_by_user events";
    } else {
      EXPECT_EQ(moved, std::vector<ObjectId>{IdOf(run, TrueIndex(run, "red ball"))});
    }
  }
}

TEST(TabletopAccuracyTest, TheBallRolledOutOfViewIsPredictedIntoTheHiddenBlock) {
  const auto run = testing::RunCoupled("roll_out", 1, 9.0, 1);
  const int ball = TrueIndex(run, "red ball"), block = TrueIndex(run, "blue block");
  const ObjectId ball_id = IdOf(run, ball), block_id = IdOf(run, block);
  Tick left = -1, true_contact = -1, model_contact = -1;
  for (const Event& event : run.events) {
    if (left < 0 && event.type == EventType::kLeftView && event.object == ball_id) left = event.tick;
    const bool pair = (event.object == ball_id && event.other == block_id) ||
                      (event.object == block_id && event.other == ball_id);
    if (model_contact < 0 && event.type == EventType::kCollided && pair) model_contact = event.tick;
  }
  const double reach = run.specs[ball].size.x() / 2.0 + run.specs[block].size.x() / 2.0 + 0.002;
  for (const auto& sample : run.samples) {
    const Eigen::Vector3d gap = sample.truth[ball].position - sample.truth[block].position;
    if (true_contact < 0 && gap.head<2>().cwiseAbs().maxCoeff() <= reach) true_contact = sample.tick;
  }
  ASSERT_GT(left, 0) << "the ball should leave the view";
  ASSERT_GT(true_contact, left);
  ASSERT_GT(model_contact, 0) << "the model should predict the collision it did not see";
  std::printf("roll_out: left view at %.2f s; collision true %.2f s, predicted %.2f s\n", left * 0.01,
              true_contact * 0.01, model_contact * 0.01);
  EXPECT_LE(std::abs(model_contact - true_contact), 20) << "within 0.2 s";
  const auto& one_second_later = run.samples[left + 100 - 1];
  ASSERT_EQ(one_second_later.tick, left + 100);
  const ObjectState* predicted = one_second_later.belief.Find(ball_id);
  EXPECT_EQ(predicted->status, ObjectStatus::kOutOfView);
  const double error = (one_second_later.truth[ball].position - ToEigen(predicted->body.position)).norm();
  std::printf("roll_out: 1 s after leaving the view the prediction is %.1f mm off\n", 1e3 * error);
  EXPECT_LT(error, 0.03);
}

TEST(TabletopAccuracyTest, TheCoveredObjectKeepsItsId) {
  const auto run = testing::RunCoupled("occlusion", 3, 8.0);
  ASSERT_EQ(run.samples.back().belief.objects.size(), 1u);
  bool occluded = false;
  for (const auto& sample : run.samples) {
    for (const ObjectState& object : sample.belief.objects) occluded |= object.status == ObjectStatus::kOccluded;
  }
  EXPECT_TRUE(occluded) << "the hand should have hidden the block for a while";
  EXPECT_EQ(run.samples.back().belief.objects.front().status, ObjectStatus::kVisible);
}

TEST(TabletopAccuracyTest, ObjectsLeavingTheViewAndComingBackKeepTheirIds) {
  const auto run = testing::RunCoupled("look_around", 1, 15.0);  // the scenario's length: its looks end by 14 s
  std::map<ObjectId, std::set<ObjectStatus>> statuses;
  for (const auto& sample : run.samples) {
    for (const ObjectState& object : sample.belief.objects) statuses[object.id].insert(object.status);
  }
  EXPECT_EQ(statuses.size(), 3u);
  int returned = 0;
  for (const Event& event : run.events) returned += event.type == EventType::kEnteredView;
  EXPECT_GE(returned, 2) << "objects should come back into view under their old ids";
  for (const auto& [id, seen] : statuses) EXPECT_TRUE(seen.contains(ObjectStatus::kOutOfView)) << "o" << id;
}

TEST(TabletopAccuracyTest, TheUsersHeadIsWithinFiveCentimetresOnceSettled) {
  const auto run = testing::RunCoupled("user_moves", 1, 7.0);
  int checked = 0;
  for (const auto& sample : run.samples) {
    const double t = static_cast<double>(sample.tick) * 0.01;
    if (!(t >= 0.5 && t <= 1.0) && t < 4.5) continue;  // the user moves between 1 s and 4 s
    ASSERT_TRUE(sample.belief.user_head) << "tick " << sample.tick;
    EXPECT_LT((ToEigen(*sample.belief.user_head) - sample.user_head_truth).norm(), 0.05) << "tick " << sample.tick;
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

//! Errors of the objects the model has visible, in samples where the head was turning (the
//! sensed angles changed since the last sample) and where it was still.
std::pair<std::vector<double>, std::vector<double>> ErrorsMovingAndStill(const testing::CoupledRun& run) {
  const auto truth_of = TruthOfIds(run);
  std::vector<double> moving, still;
  for (std::size_t k = 1; k < run.samples.size(); ++k) {
    const auto& before = run.samples[k - 1].belief.robot->joints;
    const auto& now = run.samples[k].belief.robot->joints;
    double turned = 0.0;
    for (int j = 0; j < kJointCount; ++j) turned = std::max(turned, static_cast<double>(std::fabs(now[j] - before[j])));
    for (const ObjectState& object : run.samples[k].belief.objects) {
      if (object.status != ObjectStatus::kVisible) continue;
      const double error = (run.samples[k].truth[truth_of.at(object.id)].position - ToEigen(object.body.position)).norm();
      (turned > 0.002 ? moving : still).push_back(error);
    }
  }
  return {moving, still};
}

TEST(TabletopAccuracyTest, HeadMotionIsCompensatedOrIgnoredAsConfigured) {
  PerceptionConfig ignore;
  ignore.head_motion = HeadMotion::kIgnore;
  const auto ignored = testing::RunCoupled("look_around", 1, 10.0, 10, ignore);
  const auto compensated = testing::RunCoupled("look_around", 1, 10.0);
  EXPECT_GT(compensated.counts.frames_head_moving, 10);
  EXPECT_EQ(compensated.counts.frames_ignored, 0);
  EXPECT_EQ(ignored.counts.frames_ignored, ignored.counts.frames_head_moving);
  EXPECT_GT(ignored.counts.frames_ignored, 10);
  // Compensated: frames taken while the head turns are projected from the pose it had then,
  // and place objects as well as frames from a still head.
  const auto [moving, still] = ErrorsMovingAndStill(compensated);
  ASSERT_GT(moving.size(), 10u);
  std::printf("head turning: %zu sightings, median %.1f mm, max %.1f mm; still: median %.1f mm\n", moving.size(),
              1e3 * Quantile(moving, 0.5), 1e3 * Quantile(moving, 1.0), 1e3 * Quantile(still, 0.5));
  EXPECT_LE(Quantile(moving, 0.5), 0.01);
  EXPECT_LE(Quantile(moving, 1.0), 0.02);
}

TEST(TabletopReplayTest, ThePlantRunningAheadOnItsOwnThreadGivesTheSameInputs) {
  const WorldModel model;
  const auto inputs = [&](bool ahead) {
    TabletopOptions options;
    options.plant_runs_ahead = ahead;
    TabletopSource source(MakeTabletopScenario("look_around", 4), 4, model, {}, options);
    World world(model);
    std::vector<Event> events;
    std::vector<TickInput> all;
    for (Tick tick = 1; tick <= 400; ++tick) {
      all.push_back(source.InputFor(tick, world));
      world.Step(all.back(), events);
    }
    return all;
  };
  const auto in_step = inputs(false);
  EXPECT_EQ(inputs(true), in_step);
  std::size_t observations = 0;
  for (const TickInput& input : in_step) observations += input.observations.size();
  EXPECT_GT(observations, 20u) << "the comparison should cover perception's output";
}

TEST(TabletopReplayTest, AStoredTabletopEpisodeReplaysTheModelsDecisionsExactly) {
  testing::TempEpisodePath path("tabletop-replay");
  // By 10 s the looks to the left and right have shown all three objects.
  const auto live = testing::RecordScenarioWithLiveStates(path.path(), "look_around", 2, 1000);
  StateReconstructor replay(EpisodeReader::Open(path.path()).value(), WorldModel{});
  for (Tick tick = 0; tick <= 1000; tick += 10) {
    ASSERT_EQ(EncodeState(replay.StateAt(tick)), live.states[tick]) << "tick " << tick;
  }
  const WorldState last = DecodeState(live.states.back()).value();
  EXPECT_EQ(last.objects.size(), 3u) << "the replay should have had perception's decisions to reproduce";
}

}  // namespace
}  // namespace simrip
