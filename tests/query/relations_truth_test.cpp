// SimRip — relations from the user's and the robot's views, from the mental model against the
// plant's truth.
// A tabletop scenario is recorded through the head camera and perception while the truth is
// read beside each tick (as tests/perception/coupled_run.hpp does); then, at past times, the
// stored episode answers through EpisodeQueries, and the same relation functions run once on
// the model's world and once on a world of true poses (objects, user head, robot head). Where both
// are outside the dead band they must agree; the model may only fall back to "neither".
// The scene is glance_and_drag: the robot glances at the user, then watches the table while the
// user drags a ball toward their edge past the others.
#include <cstdio>
#include <map>
#include <set>
#include <tuple>

#include <gtest/gtest.h>

#include "tabletop/scenario_registry.hpp"
#include "query/episode_queries.hpp"
#include "query/relations.hpp"
#include "tabletop/tabletop_source.hpp"
#include "tests/recorded_episode.hpp"

namespace simrip {
namespace {

//! What the plant really had at one tick, by plant object index.
struct TrueTick {
  std::vector<Eigen::Vector3d> objects;
  Eigen::Vector3d user_head;
  Eigen::Isometry3d X_WH;  //!< the robot's head
};

struct Recorded {
  std::map<Tick, TrueTick> truth;  //!< every tick
  std::unique_ptr<EpisodeQueries> queries;
};

Recorded Record(const std::filesystem::path& path, std::uint64_t seed, Tick ticks) {
  const WorldModel model;
  TabletopSource source(MakeTabletopScenario("glance_and_drag", seed), seed, model, {},
                        TabletopOptions{.perception = {}, .plant_runs_ahead = false});
  Recorded recorded;
  testing::RecordWithLiveStates(
      path, ticks,
      [&](Tick tick, const World& belief) {
        TickInput input = source.InputFor(tick, belief);
        const PlantTruth truth(source.scenario().plant());
        TrueTick& now = recorded.truth[tick];
        for (int i = 0; i < truth.object_count(); ++i) now.objects.push_back(truth.object(i).position);
        now.user_head = truth.user_head();
        now.X_WH = truth.head_pose();
        return input;
      },
      {}, "glance_and_drag");
  recorded.queries = std::move(EpisodeQueries::Open(path).value());
  return recorded;
}

Vec3 ToVec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

//! Each model id's true object: the one nearest where the model first put it.
std::map<ObjectId, int> TruthOfIds(const Recorded& recorded) {
  std::map<ObjectId, int> truth_of;
  const auto appeared = recorded.queries->Events(TimeSpec::At(0.0), TimeSpec::Latest(), EventType::kAppeared, {});
  for (const EventAtTime& event : appeared.value()) {
    const WorldView world = recorded.queries->WorldAt(TimeSpec::At(event.t)).value();
    const TrueTick& truth = recorded.truth.at(event.event.tick);
    for (const ObjectView& object : world.objects) {
      if (object.id != event.event.object) continue;
      const Eigen::Vector3d p(object.position[0], object.position[1], object.position[2]);
      int best = 0;
      for (int i = 1; i < static_cast<int>(truth.objects.size()); ++i) {
        if ((truth.objects[i] - p).norm() < (truth.objects[best] - p).norm()) best = i;
      }
      truth_of[object.id] = best;
    }
  }
  return truth_of;
}

//! The model's world with every object it has moved to its true place, and the true user head
//! and robot head.
WorldView TrueWorld(const WorldView& model, const TrueTick& truth, const std::map<ObjectId, int>& truth_of) {
  WorldView world = model;
  for (ObjectView& object : world.objects) object.position = ToVec3(truth.objects[truth_of.at(object.id)]);
  world.user_head = ToVec3(truth.user_head);
  const Eigen::Quaterniond q(truth.X_WH.linear());
  world.robot->head_position = ToVec3(truth.X_WH.translation());
  world.robot->head_quaternion = {q.w(), q.x(), q.y(), q.z()};
  return world;
}

//! Which of a pair of opposite relations holds for each candidate: +1 the first, -1 the
//! second, 0 neither.
std::map<ObjectId, int> Verdicts(const WorldView& world, const ViewerSpec& viewer, const RelationQuery& first,
                                 const RelationQuery& second) {
  std::map<ObjectId, int> verdicts;
  for (const ObjectView& object : world.objects) verdicts[object.id] = 0;
  const RelationAnswer holds = Relate(world, viewer, first).value(), opposite = Relate(world, viewer, second).value();
  for (const RelationHit& hit : holds.hits) verdicts[hit.id] += 1;
  for (const RelationHit& hit : opposite.hits) verdicts[hit.id] -= 1;
  return verdicts;
}

struct Tally {
  int compared = 0;     //!< viewer-candidate-ref-relation cases where the truth is outside the band
  int agreed = 0;       //!< ... and the model says the same
  int neither = 0;      //!< ... and the model says neither
  int contradicted = 0; //!< ... and the model says the opposite
};

TEST(RelationsTruthTest, TheUsersAndTheRobotsViewsFromTheModelAgreeWithTheTruthOutsideTheDeadBand) {
  testing::TempEpisodePath path("relations-truth");
  const Recorded recorded = Record(path.path(), 1, 1000);
  const auto truth_of = TruthOfIds(recorded);
  ASSERT_GE(truth_of.size(), 2u);
  const std::vector<std::pair<Relation, Relation>> pairs{
      {Relation::kLeftOf, Relation::kRightOf}, {Relation::kInFrontOf, Relation::kBehind}, {Relation::kNear, Relation::kFar}};
  const std::vector<ViewerSpec> viewers{{ViewerKind::kUser, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0},
                                        {ViewerKind::kRobot, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0}};
  Tally tally;
  int times = 0;
  // The first true verdict of each (viewer, candidate, ref, relation pair), to see the drag change some.
  std::map<std::tuple<int, ObjectId, std::optional<ObjectId>, int>, int> first_verdict;
  std::set<std::tuple<int, ObjectId, std::optional<ObjectId>, int>> changed;
  for (int half_seconds = 5; half_seconds <= 20; ++half_seconds) {
    const double t = 0.5 * half_seconds;
    const WorldView model = recorded.queries->WorldAt(TimeSpec::At(t)).value();
    ASSERT_TRUE(model.user_head) << "the user should be tracked by t=" << t;
    const WorldView truth = TrueWorld(model, recorded.truth.at(model.tick), truth_of);
    ++times;
    std::vector<RelationRef> refs{RelationRef{}};
    for (const ObjectView& object : model.objects) {
      if (object.status != ObjectStatus::kGone) refs.push_back(RelationRef{object.id});
    }
    for (std::size_t v = 0; v < viewers.size(); ++v) {
      for (const RelationRef& ref : refs) {
        for (std::size_t p = 0; p < pairs.size(); ++p) {
          const auto& [a, b] = pairs[p];
          const RelationQuery first{a, ref, std::nullopt}, second{b, ref, std::nullopt};
          const auto believed = Verdicts(model, viewers[v], first, second);
          for (const auto& [id, real] : Verdicts(truth, viewers[v], first, second)) {
            const auto key = std::make_tuple(static_cast<int>(v), id, ref.object, static_cast<int>(p));
            if (first_verdict.try_emplace(key, real).first->second != real) changed.insert(key);
            if (real == 0) continue;
            ++tally.compared;
            const int said = believed.at(id);
            if (said == real) ++tally.agreed;
            if (said == 0) ++tally.neither;
            if (said == -real) {
              ++tally.contradicted;
              ADD_FAILURE() << "t=" << t << " from " << ViewerName(viewers[v]) << ": o" << id << " "
                            << RelationName(real > 0 ? a : b) << " "
                            << (ref.object ? FormatObjectId(*ref.object) : "viewer") << " is true, the model says "
                            << RelationName(real > 0 ? b : a);
            }
          }
        }
      }
    }
  }
  std::printf("glance_and_drag: %d times, %d comparisons outside the dead band, %d agree, %d neither, %d contradict; "
              "%zu true verdicts changed during the episode\n",
              times, tally.compared, tally.agreed, tally.neither, tally.contradicted, changed.size());
  EXPECT_GT(tally.compared, 500);
  EXPECT_GE(changed.size(), 4u) << "the drag should change what is true, so the times ask different questions";
  EXPECT_EQ(tally.contradicted, 0);
  EXPECT_GE(tally.agreed, 0.9 * tally.compared) << "the model should not often fall back to neither";
}

}  // namespace
}  // namespace simrip
