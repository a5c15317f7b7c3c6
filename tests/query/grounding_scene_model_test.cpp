// SimRip — the "grounding" scenario as the mental model has it: recorded through the head
// camera and perception, then asked, as GET /v1/relations?viewer=user&relation=left_of asks,
// what was on the user's left just before they changed seats and what is at the end. The model
// must track all six objects as the vision reports them and the user's head at both seats, and
// the left sets must be the scene's design (plant/scenarios/grounding.cpp): before, the heavy
// and light blue blocks, the red block, the blue ball and the green ball; at the end, the other
// heavy blue block and the green ball.
#include <cmath>
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "tabletop/scenario_registry.hpp"
#include "query/episode_queries.hpp"
#include "query/relations.hpp"
#include "tests/recorded_episode.hpp"

namespace simrip {
namespace {

//! Just before the user gets up (the seat move starts at 4 s): the robot has watched the
//! table since 2 s.
constexpr double kBeforeMove = 3.9;

//! What perception should report for each of the scene's objects.
struct Expected {
  std::string colour;
  Shape shape;
};

const std::map<std::string, Expected>& ExpectedLooks() {
  static const std::map<std::string, Expected> kLooks{
      {"heavy blue", {"blue", Shape::kBlock}},      {"light blue", {"blue", Shape::kBlock}},
      {"other heavy blue", {"blue", Shape::kBlock}}, {"red block", {"red", Shape::kBlock}},
      {"blue ball", {"blue", Shape::kBall}},         {"green ball", {"green", Shape::kBall}},
  };
  return kLooks;
}

//! Each model object's scene name: the scene object within 3 cm of it in the table plane
//! (nothing on this table moves); "" when none is.
std::map<ObjectId, std::string> NamesOf(const WorldView& world, const Scene& scene) {
  std::map<ObjectId, std::string> names;
  for (const ObjectView& object : world.objects) {
    std::string& name = names[object.id];
    for (const SceneObject& truth : scene.objects) {
      if (std::hypot(object.position[0] - truth.position.x(), object.position[1] - truth.position.y()) < 0.03) {
        name = truth.name;
      }
    }
  }
  return names;
}

//! The names of the objects the model puts on the user's left at world.t.
std::set<std::string> LeftOfUser(const WorldView& world, const std::map<ObjectId, std::string>& names) {
  const ViewerSpec user{ViewerKind::kUser, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0};
  const QueryResult<RelationAnswer> left = Relate(world, user, {Relation::kLeftOf, RelationRef{}, std::nullopt});
  EXPECT_TRUE(left.has_value()) << "t=" << world.t;
  std::set<std::string> found;
  if (!left) return found;
  for (const RelationHit& hit : left->hits) found.insert(names.at(hit.id));
  return found;
}

//! The model's world at `t`, checked: six objects on the table, each one of the scene's as
//! the vision reports it, and the user's head near `seat`.
void ExpectTracked(const WorldView& world, const Scene& scene, double seat,
                   const std::map<ObjectId, std::string>& names) {
  std::set<std::string> seen;
  for (const ObjectView& object : world.objects) {
    const std::string& name = names.at(object.id);
    ASSERT_FALSE(name.empty()) << "t=" << world.t << ": " << FormatObjectId(object.id) << " is none of the scene's";
    EXPECT_NE(object.status, ObjectStatus::kGone) << name;
    EXPECT_TRUE(seen.insert(name).second) << "t=" << world.t << ": two objects for " << name;
    const Expected& look = ExpectedLooks().at(name);
    EXPECT_EQ(object.properties.color.name, look.colour) << name;
    EXPECT_EQ(object.properties.shape, look.shape) << name;
  }
  EXPECT_EQ(seen.size(), scene.objects.size()) << "t=" << world.t;
  ASSERT_TRUE(world.user_head.has_value()) << "t=" << world.t << ": the robot glanced at the user";
  const Eigen::Vector3d head((*world.user_head)[0], (*world.user_head)[1], (*world.user_head)[2]);
  EXPECT_LT((head - Eigen::Vector3d(0.75, seat, 0.35)).norm(), 0.05)
      << "t=" << world.t << ": the head at " << head.transpose() << ", the seat at y = " << seat;
}

class GroundingSceneModelTest : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(GroundingSceneModelTest, TheModelHasTheBlocksOnTheUsersLeftBeforeTheMoveAndTheOtherBlockAfter) {
  const std::uint64_t seed = GetParam();
  const Scene scene = *BuiltInScene("grounding", seed);
  const double seat_after = scene.actions.front().seat;
  ASSERT_EQ(scene.actions.front().kind, SceneAction::Kind::kMoveSeat);
  testing::TempEpisodePath path("grounding-model");
  const auto ticks = static_cast<Tick>(std::llround(scene.seconds / WorldModel{}.dt_seconds()));
  testing::RecordScenarioWithLiveStates(path.path(), "grounding", seed, ticks);
  const auto queries = std::move(EpisodeQueries::Open(path.path()).value());

  const WorldView before = queries->WorldAt(TimeSpec::At(kBeforeMove)).value();
  const auto names_before = NamesOf(before, scene);
  ExpectTracked(before, scene, scene.seat, names_before);
  EXPECT_EQ(LeftOfUser(before, names_before),
            (std::set<std::string>{"heavy blue", "light blue", "red block", "blue ball", "green ball"}))
      << "seed " << seed << ", before the move";

  const WorldView now = queries->WorldAt(TimeSpec::Latest()).value();
  EXPECT_GT(now.t, scene.seconds - 0.1);
  const auto names_now = NamesOf(now, scene);
  ExpectTracked(now, scene, seat_after, names_now);
  EXPECT_EQ(LeftOfUser(now, names_now), (std::set<std::string>{"other heavy blue", "green ball"}))
      << "seed " << seed << ", at the end";
}

// Recording runs the plant, the camera and perception, so a few seeds: one for each side of
// the pair the heavy block takes and each side the red block takes.
INSTANTIATE_TEST_SUITE_P(Seeds, GroundingSceneModelTest, ::testing::Values(0u, 3u, 7u, 9u));

}  // namespace
}  // namespace simrip
