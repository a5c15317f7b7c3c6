// SimRip — the 3-D Objecter's decisions on hand-made percepts, closed around a real mental
// model: new objects, sightings, velocities, out of view against occluded, disappearance after
// the documented number of frames in plain view from a settled camera and never while the arm,
// another object, a region where it should be or a moving camera explains the miss, and
// re-identification of an object coming back into view or knocked away.
#include "perception/objecter_3d.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "perception/colour_names.hpp"
#include "robot/kinematics.hpp"
#include "world/self_image.hpp"
#include "world/world.hpp"

namespace simrip {
namespace {

constexpr std::array<std::uint8_t, 3> kRed{200, 30, 30};
constexpr std::array<std::uint8_t, 3> kBlue{40, 60, 220};

Eigen::Vector3d ToEigen3(const Vec3& v) { return {v[0], v[1], v[2]}; }

ObjectPercept Percept(const Eigen::Vector3d& p_W, const std::array<std::uint8_t, 3>& rgb, double size = 0.05,
                      Shape shape = Shape::kBall) {
  ObjectPercept percept;
  percept.p_W = p_W;
  percept.size = size;
  percept.shape = shape;
  percept.lab = LabOfRgb(rgb);
  percept.color = NameColour(percept.lab);
  percept.confirmed = true;
  return percept;
}

//! A camera 0.6 m above the robot's side of the table looking at its middle: it sees the
//! table from x ≈ −0.3 to 0.35 and y ≈ ±0.3, not the far corners.
render::Camera TableCamera() {
  return {render::IntrinsicsFromHorizontalFov(640, 480, 1.0), *render::LookAt({-0.45, 0.0, 0.6}, {0.05, 0.0, 0.0})};
}

//! The Objecter and a mental model it feeds, one frame per 10 ticks as at 10 Hz.
struct Loop {
  WorldModel model;
  World world{model};
  Objecter3D objecter{model};
  render::Camera camera = TableCamera();
  std::optional<RobotReading> robot;  //!< the proprioception each frame's tick hands the world
  bool head_moving = false;
  bool background_learned = false;
  std::optional<HandPercept> hand;  //!< the user's hand in each frame, if any
  std::vector<Event> events;

  std::vector<Observation> Frame(std::vector<ObjectPercept> percepts) {
    FramePercepts frame;
    frame.camera = camera;
    frame.objects = std::move(percepts);
    frame.head_moving = head_moving;
    frame.background_learned = background_learned;
    frame.hand = hand;
    const Tick tick = world.tick() + 1;
    TickInput input;
    input.observations = objecter.Update(frame, world.Save(), tick);
    input.robot = robot;
    world.Step(input, events);
    for (int i = 0; i < 9; ++i) world.Step({}, events);
    return input.observations;
  }
  const ObjectState& Object(ObjectId id) const {
    static WorldState state;
    state = world.Save();
    return *state.Find(id);
  }
};

TEST(Objecter3DTest, AConfirmedPerceptOnTheTableBecomesAnObject) {
  Loop loop;
  ObjectPercept unconfirmed = Percept({0.0, 0.1, 0.025}, kRed);
  unconfirmed.confirmed = false;
  ObjectPercept cut = Percept({0.1, -0.1, 0.025}, kRed);
  cut.partly_hidden = true;
  const ObjectPercept off_table = Percept({0.0, 0.7, 0.025}, kRed);
  EXPECT_TRUE(loop.Frame({unconfirmed, cut, off_table}).empty());

  const auto observations = loop.Frame({Percept({0.05, 0.1, 0.0}, kBlue, 0.06, Shape::kBlock)});
  ASSERT_EQ(observations.size(), 1u);
  EXPECT_EQ(observations[0].kind, ObservationKind::kAppear);
  EXPECT_EQ(observations[0].properties.shape, Shape::kBlock);
  EXPECT_EQ(observations[0].properties.color.name, "blue");
  EXPECT_DOUBLE_EQ(observations[0].properties.size[0], 0.06);
  // Resting on the table: the centre is half an edge up, whatever height the percept said, and
  // seated a hair into the table, so that the model's table holds it from the first step.
  ASSERT_TRUE(observations[0].position.has_value());
  const Vec3 centre = *observations[0].position;
  EXPECT_EQ(centre[0], 0.05);
  EXPECT_EQ(centre[1], 0.1);
  EXPECT_EQ(centre[2], SeatedHeight(observations[0].properties));
  EXPECT_LT(centre[2], 0.03);
  EXPECT_GT(centre[2], 0.03 - 1e-5);
  EXPECT_EQ(loop.Object(1).status, ObjectStatus::kVisible);
}

TEST(Objecter3DTest, APerceptInsideAKnownObjectIsNotANewObject) {
  // The far block of `grounding` (seed 3) seen from low and near: every other frame its
  // outline read round, so its percept was a ball, 1 cm off and 6 cm across (the size a ball
  // of its area would have), shaded darker. That matches the block beyond the gate, and made a
  // new ball inside it, which the world pushed off the block, out of view, again and again.
  Loop loop;
  loop.Frame({Percept({0.05, 0.1, 0.0}, kBlue, 0.04, Shape::kBlock)});
  loop.Frame({Percept({0.05, 0.1, 0.0}, kBlue, 0.04, Shape::kBlock)});
  ObjectPercept as_ball = Percept({0.042, 0.107, 0.0}, kBlue, 0.058, Shape::kBall);
  as_ball.lab += Eigen::Vector3d(-20.0, -9.0, 15.0);
  for (int frame = 0; frame < 4; ++frame) {
    for (const Observation& observation : loop.Frame({as_ball})) {
      EXPECT_NE(observation.kind, ObservationKind::kAppear) << "frame " << frame;
    }
    loop.Frame({Percept({0.05, 0.1, 0.0}, kBlue, 0.04, Shape::kBlock)});
  }
  EXPECT_EQ(loop.world.Save().next_id, 2u);
  EXPECT_EQ(loop.Object(1).status, ObjectStatus::kVisible);
  EXPECT_NEAR(loop.Object(1).body.position[0], 0.05, 1e-3);

  // One beside it, touching, is new: two resting objects are that far apart at least.
  const auto beside = loop.Frame({Percept({0.05, 0.1, 0.0}, kBlue, 0.04, Shape::kBlock),
                                  Percept({0.05, 0.141, 0.0}, kRed, 0.04, Shape::kBlock)});
  EXPECT_EQ(std::count_if(beside.begin(), beside.end(),
                          [](const Observation& o) { return o.kind == ObservationKind::kAppear; }),
            1);
}

TEST(Objecter3DTest, ASightingMovesTheObjectOnlyBeyondTheNoise) {
  Loop loop;
  loop.Frame({Percept({0.0, 0.0, 0.025}, kRed)});
  auto still = loop.Frame({Percept({0.001, 0.0, 0.025}, kRed)});
  ASSERT_EQ(still.size(), 1u);
  EXPECT_EQ(still[0].kind, ObservationKind::kUpdate);
  EXPECT_EQ(still[0].object, 1u);
  EXPECT_FALSE(still[0].position) << "1 mm is noise: the resting object stays where it is";
  EXPECT_FALSE(still[0].velocity);

  auto moved = loop.Frame({Percept({0.021, 0.0, 0.025}, kRed)});
  ASSERT_EQ(moved.size(), 1u);
  ASSERT_TRUE(moved[0].position);
  EXPECT_NEAR((*moved[0].position)[0], 0.021, 1e-12);
  ASSERT_TRUE(moved[0].velocity) << "two frames 0.1 s apart give a velocity";
  EXPECT_NEAR((*moved[0].velocity)[0], 0.2, 1e-9);
  EXPECT_EQ(loop.Object(1).properties.color.name, "red");
}

TEST(Objecter3DTest, AnObjectUnseenIsOutOfViewOrOccludedByWhereTheCameraPutsIt) {
  Loop loop;
  loop.Frame({Percept({0.0, 0.0, 0.025}, kRed), Percept({0.0, 0.2, 0.025}, kBlue)});
  // The camera turns away from the blue ball; the red one stays in sight, hidden.
  loop.camera = {loop.camera.intrinsics, *render::LookAt({-0.45, 0.0, 0.6}, {0.05, -0.25, 0.0})};
  const auto observations = loop.Frame({});
  ASSERT_EQ(observations.size(), 2u);
  EXPECT_EQ(loop.Object(1).status, ObjectStatus::kOccluded);
  EXPECT_EQ(loop.Object(2).status, ObjectStatus::kOutOfView);
  // Repeats change nothing, so the log does not fill with them.
  EXPECT_TRUE(loop.Frame({}).empty());
}

TEST(Objecter3DTest, AnObjectMissedInSightForTheDocumentedFramesDisappears) {
  Loop loop;
  loop.Frame({Percept({0.0, 0.0, 0.025}, kRed)});
  const int frames = loop.objecter.config().disappear_after;
  for (int i = 1; i < frames; ++i) {
    for (const Observation& o : loop.Frame({})) EXPECT_NE(o.kind, ObservationKind::kRemove) << "frame " << i;
  }
  EXPECT_EQ(loop.Object(1).status, ObjectStatus::kOccluded);
  const auto last = loop.Frame({});
  ASSERT_EQ(last.size(), 1u);
  EXPECT_EQ(last[0].kind, ObservationKind::kRemove);
  EXPECT_EQ(loop.Object(1).status, ObjectStatus::kGone);
  ASSERT_FALSE(loop.events.empty());
  EXPECT_EQ(loop.events.back().type, EventType::kDisappeared);
}

bool AnyRemoved(const std::vector<Observation>& observations) {
  return std::any_of(observations.begin(), observations.end(),
                     [](const Observation& o) { return o.kind == ObservationKind::kRemove; });
}

RobotReading ReadingOf(const JointVector& q) {
  RobotReading reading;
  for (int i = 0; i < kJointCount; ++i) reading.joints[i] = static_cast<float>(q[i]);
  return reading;
}

TEST(Objecter3DTest, AnObjectTheArmCoversStaysOccludedAndIsSeenAgainUnderItsId) {
  Loop loop;
  // The arm leaning over the table; the ball rests where TableCamera sees it behind the
  // middle of the third link.
  JointVector leaning = JointVector::Zero();
  leaning[1] = 1.0;
  const Eigen::Vector3d eye = loop.camera.X_WC.translation();
  const Eigen::Vector3d link = ForwardKinematics(SelfImageArm(loop.model), leaning).link_centre_W[2];
  const Eigen::Vector3d p_W = eye + (0.025 - eye.z()) / (link.z() - eye.z()) * (link - eye);
  loop.robot = ReadingOf(JointVector::Zero());  // standing up, out of the view
  loop.Frame({Percept(p_W, kRed)});
  loop.robot = ReadingOf(leaning);
  for (int i = 0; i < 2 * loop.objecter.config().disappear_after; ++i) {
    EXPECT_FALSE(AnyRemoved(loop.Frame({}))) << "frame " << i;
  }
  EXPECT_EQ(loop.Object(1).status, ObjectStatus::kOccluded);
  loop.robot = ReadingOf(JointVector::Zero());
  for (const Observation& o : loop.Frame({Percept(p_W, kRed)})) EXPECT_NE(o.kind, ObservationKind::kAppear);
  EXPECT_EQ(loop.Object(1).status, ObjectStatus::kVisible);
  EXPECT_EQ(loop.world.Save().next_id, 2u);
}

TEST(Objecter3DTest, AnObjectBehindANearerOneStaysOccludedAndIsSeenAgainUnderItsId) {
  Loop loop;
  const Eigen::Vector3d near(-0.1, 0.0, 0.025), far(0.1, 0.0, 0.025);
  loop.Frame({Percept(near, kRed), Percept(far, kBlue)});
  // Low along the row: the red ball stands in front of the blue one.
  const render::Camera above = loop.camera;
  loop.camera = {above.intrinsics, *render::LookAt({-0.45, 0.0, 0.1}, {0.2, 0.0, 0.0})};
  for (int i = 0; i < 2 * loop.objecter.config().disappear_after; ++i) {
    EXPECT_FALSE(AnyRemoved(loop.Frame({Percept(near, kRed)}))) << "frame " << i;
  }
  EXPECT_EQ(loop.Object(2).status, ObjectStatus::kOccluded);
  loop.camera = above;
  for (const Observation& o : loop.Frame({Percept(near, kRed), Percept(far, kBlue)})) {
    EXPECT_NE(o.kind, ObservationKind::kAppear);
  }
  EXPECT_EQ(loop.Object(2).status, ObjectStatus::kVisible);
  EXPECT_EQ(loop.world.Save().next_id, 3u);
}

TEST(Objecter3DTest, FramesFromAMovingOrRelearningCameraAreNoEvidenceOfAbsence) {
  Loop loop;
  loop.Frame({Percept({0.0, 0.0, 0.025}, kRed)});
  // The head pans slowly: the ball stays in sight, unseen, frame after frame.
  loop.head_moving = true;
  const int after = loop.objecter.config().disappear_after, settle = loop.objecter.config().settle_frames;
  for (int i = 0; i < 2 * after; ++i) {
    loop.camera.X_WC.rotate(Eigen::AngleAxisd(0.0005, Eigen::Vector3d::UnitY()));
    EXPECT_FALSE(AnyRemoved(loop.Frame({}))) << "moving frame " << i;
  }
  loop.head_moving = false;
  loop.background_learned = true;
  EXPECT_FALSE(AnyRemoved(loop.Frame({})));
  loop.background_learned = false;
  // Settled `settle_frames` after the last new view, the misses count: gone `disappear_after`
  // frames later, not sooner. The fix hides nothing truly removed.
  for (int i = 1; i < settle - 1 + after; ++i) EXPECT_FALSE(AnyRemoved(loop.Frame({}))) << "still frame " << i;
  EXPECT_TRUE(AnyRemoved(loop.Frame({})));
  EXPECT_EQ(loop.Object(1).status, ObjectStatus::kGone);
}

//! Where the ray through pixel (u, v) meets the plane z = height.
Eigen::Vector3d OnPlane(const render::Camera& camera, const Eigen::Vector2d& uv, double height) {
  const Eigen::Vector3d ray = camera.X_WC.linear() * render::PixelRay(camera.intrinsics, uv.x(), uv.y());
  const Eigen::Vector3d eye = camera.X_WC.translation();
  return eye + (height - eye.z()) / ray.z() * ray;
}

TEST(Objecter3DTest, ARegionOfTwoObjectsTouchingInTheImageIsNoNewObject) {
  Loop loop;
  // Low along the table, a blue ball farther off shows 50 pixels up and left of the red one:
  // their images run into one another.
  const render::Camera low{loop.camera.intrinsics, *render::LookAt({-0.45, 0.0, 0.15}, {0.2, 0.0, 0.0})};
  const Eigen::Vector3d red(-0.1, 0.0, 0.0225);
  const Eigen::Vector2d red_uv = *render::Project(low, red);
  const Eigen::Vector3d blue = OnPlane(low, red_uv + Eigen::Vector2d(-30.0, -40.0), 0.0225);
  loop.Frame({Percept(red, kRed, 0.045), Percept(blue, kBlue, 0.045)});
  loop.camera = low;
  // The vision reads one region, of their mean colour, matching neither; its centroid's ray
  // meets the table between them, inside neither there.
  ObjectPercept merged = Percept(OnPlane(low, red_uv + Eigen::Vector2d(-15.0, -20.0), 0.0225), kRed, 0.045);
  ASSERT_GT((merged.p_W - red).head<2>().norm(), 0.04);
  ASSERT_GT((merged.p_W - blue).head<2>().norm(), 0.04);
  merged.lab = (LabOfRgb(kRed) + LabOfRgb(kBlue)) / 2.0;
  merged.color = NameColour(merged.lab);
  for (int i = 0; i < 2 * loop.objecter.config().disappear_after; ++i) {
    for (const Observation& o : loop.Frame({merged})) {
      EXPECT_NE(o.kind, ObservationKind::kAppear) << "frame " << i;
      EXPECT_NE(o.kind, ObservationKind::kRemove) << "frame " << i;
    }
  }
  EXPECT_EQ(loop.world.Save().next_id, 3u);
  EXPECT_EQ(loop.Object(1).status, ObjectStatus::kOccluded);
  EXPECT_EQ(loop.Object(2).status, ObjectStatus::kOccluded);
}

TEST(Objecter3DTest, AnObjectKnockedAwayInOneFrameKeepsItsIdAndDoesNotFly) {
  Loop loop;
  const Eigen::Vector3d from(0.0, 0.0, 0.025), to(0.12, 0.08, 0.025);
  loop.Frame({Percept(from, kRed), Percept({-0.15, -0.15, 0.025}, kBlue)});
  loop.Frame({Percept(from, kRed), Percept({-0.15, -0.15, 0.025}, kBlue)});
  // The arm's brush sends the ball 14 cm between two frames: far past the tracking gate.
  const auto knocked = loop.Frame({Percept(to, kRed), Percept({-0.15, -0.15, 0.025}, kBlue)});
  for (const Observation& o : knocked) EXPECT_NE(o.kind, ObservationKind::kAppear);
  EXPECT_EQ(loop.world.Save().next_id, 3u) << "no new object";
  EXPECT_NEAR(loop.Object(1).body.position[0], to.x(), 0.005);
  EXPECT_NEAR(loop.Object(1).body.position[1], to.y(), 0.005);
  EXPECT_LT(Eigen::Vector3d(loop.Object(1).body.linear_velocity[0], loop.Object(1).body.linear_velocity[1], 0.0).norm(), 0.05)
      << "a jump is not a velocity";
  EXPECT_EQ(loop.Object(1).status, ObjectStatus::kVisible);
}

TEST(Objecter3DTest, ANewObjectUnlikeAnyLostOneOrFarFromItIsNew) {
  Loop loop;
  loop.Frame({Percept({0.0, 0.0, 0.025}, kRed)});
  loop.Frame({Percept({0.0, 0.0, 0.025}, kRed)});
  // The red ball is gone from its place; a blue one shows nearby, a red one 30 cm off.
  const auto seen = loop.Frame({Percept({0.1, 0.0, 0.025}, kBlue), Percept({0.0, 0.3, 0.025}, kRed)});
  EXPECT_EQ(std::count_if(seen.begin(), seen.end(), [](const Observation& o) { return o.kind == ObservationKind::kAppear; }),
            2);
  EXPECT_NEAR(loop.Object(1).body.position[0], 0.0, 1e-3) << "the red ball was not moved to either";
}

TEST(Objecter3DTest, AnObjectTheUsersHandCoveredIsTheNewcomerThatLooksLikeItAnywhereOnTheTable) {
  // The hand comes down on a red ball and a blue one beside it, shoves, and leaves: the red
  // ball shows 36 cm off, farther than a knock lands, and the blue one is not seen. The red
  // newcomer is the red ball; a percept unlike any object the hand covered is new.
  Loop loop;
  const Eigen::Vector3d red_at(0.0, -0.15, 0.025), blue_at(0.06, -0.15, 0.025);
  loop.Frame({Percept(red_at, kRed), Percept(blue_at, kBlue)});
  const Eigen::Vector2d uv = *render::Project(loop.camera, red_at);
  loop.hand = HandPercept{red_at + Eigen::Vector3d(0.03, 0.0, 0.03), cv::Rect(int(uv.x()) - 60, int(uv.y()) - 60, 120, 120)};
  loop.Frame({});
  ASSERT_EQ(loop.Object(1).status, ObjectStatus::kOccluded);
  loop.hand.reset();
  const Eigen::Vector3d landed(0.1, 0.2, 0.025);
  const auto seen = loop.Frame({Percept(landed, kRed), Percept({-0.1, 0.15, 0.025}, kRed, 0.05, Shape::kBlock)});
  EXPECT_EQ(std::count_if(seen.begin(), seen.end(), [](const Observation& o) { return o.kind == ObservationKind::kAppear; }),
            1) << "only the block is new";
  EXPECT_NEAR(loop.Object(1).body.position[0], landed.x(), 1e-3);
  EXPECT_NEAR(loop.Object(1).body.position[1], landed.y(), 1e-3);
  EXPECT_NEAR(loop.Object(2).body.position[1], blue_at.y(), 1e-3) << "the blue ball stays where the model had it";
}

TEST(Objecter3DTest, ARegionWhereTheObjectShouldBeKeepsItsMissesFromCounting) {
  Loop loop;
  loop.Frame({Percept({0.0, 0.0, 0.025}, kRed)});
  // Something is seen where the ball should be, matching it nowhere near (another colour, not
  // yet confirmed): the ball may be in it, mis-seen, so it is not judged gone.
  ObjectPercept there = Percept({0.01, 0.0, 0.025}, kBlue, 0.08, Shape::kBlock);
  there.confirmed = false;
  for (int i = 0; i < 3 * loop.objecter.config().disappear_after; ++i) {
    EXPECT_FALSE(AnyRemoved(loop.Frame({there}))) << "frame " << i;
  }
  EXPECT_EQ(loop.Object(1).status, ObjectStatus::kOccluded);
  for (int i = 0; i < loop.objecter.config().disappear_after; ++i) loop.Frame({});
  EXPECT_EQ(loop.Object(1).status, ObjectStatus::kGone) << "once the place is empty, the misses count";
}

TEST(Objecter3DTest, AnObjectTheModelHasFallenOffTheTableIsGoneAtTheNextFrame) {
  Loop loop;
  // A ball near the side edge, rolling off it in the model's own physics, out of view.
  loop.Frame({Percept({0.0, 0.56, 0.025}, kRed)});
  ASSERT_EQ(loop.Object(1).status, ObjectStatus::kVisible);
  WorldState state = loop.world.Save();
  state.objects[0].body.linear_velocity = {0.0, 0.8, 0.0};
  loop.world.Restore(state);
  std::vector<Observation> last;
  for (int i = 0; i < 20 && loop.Object(1).status != ObjectStatus::kGone; ++i) {
    ASSERT_GT(loop.Object(1).body.position[2], -0.75 + 0.02) << "judged gone before it reached the floor";
    last = loop.Frame({});
  }
  EXPECT_EQ(loop.Object(1).status, ObjectStatus::kGone);
  ASSERT_EQ(last.size(), 1u);
  EXPECT_EQ(last[0].kind, ObservationKind::kRemove);
  EXPECT_LT(loop.Object(1).body.position[2], -loop.objecter.config().fallen_depth) << "only once it fell";
}

TEST(Objecter3DTest, AnObjectOnlyTheModelsPhysicsMovedIsLookedForWhereItWasSeen) {
  // A neighbour's correction, or a brush of the self-image, shoves a ball 5 cm in the model
  // while the camera does not see it; the true ball never moved. Missed at the new place, it
  // goes back to where it was seen, and only misses there count.
  Loop loop;
  const Eigen::Vector3d seen(0.0, 0.1, 0.025);
  loop.Frame({Percept(seen, kRed)});
  WorldState state = loop.world.Save();
  state.objects[0].body.position = {0.05, 0.1, 0.025};
  loop.world.Restore(state);
  EXPECT_FALSE(AnyRemoved(loop.Frame({})));
  const Vec3& now = loop.Object(1).body.position;
  EXPECT_LT(std::hypot(now[0] - seen.x(), now[1] - seen.y()), 0.002) << "back where it was seen";
  const int frames = loop.objecter.config().disappear_after;
  for (int i = 1; i < frames; ++i) EXPECT_FALSE(AnyRemoved(loop.Frame({}))) << "frame " << i;
  EXPECT_TRUE(AnyRemoved(loop.Frame({}))) << "missed where it was seen, it is gone";
}

TEST(Objecter3DTest, AFaceTurnedFromTheLightIsTheSameObject) {
  // Seen low from the side, a token shows the faces away from the light: half as light, and
  // with its chroma shrunk toward grey (issue 16's blue block: Lab 74,170,58 became 37,153,85).
  Loop loop;
  loop.Frame({Percept({0.0, 0.0, 0.025}, kBlue)});
  const std::array<std::uint8_t, 3> dim{20, 30, 110};
  const auto observations = loop.Frame({Percept({0.0, 0.0, 0.025}, dim)});
  ASSERT_EQ(observations.size(), 1u);
  EXPECT_EQ(observations[0].kind, ObservationKind::kUpdate);
  EXPECT_EQ(loop.Object(1).status, ObjectStatus::kVisible);
}

TEST(Objecter3DTest, OutOfViewFramesDoNotCountTowardDisappearance) {
  Loop loop;
  loop.Frame({Percept({0.0, 0.2, 0.025}, kBlue)});
  const render::Camera ahead = loop.camera;
  loop.camera = {ahead.intrinsics, *render::LookAt({-0.45, 0.0, 0.6}, {0.05, -0.25, 0.0})};
  for (int i = 0; i < 2 * loop.objecter.config().disappear_after; ++i) loop.Frame({});
  EXPECT_EQ(loop.Object(1).status, ObjectStatus::kOutOfView);
  loop.camera = ahead;
  loop.Frame({Percept({0.0, 0.2, 0.025}, kBlue)});
  EXPECT_EQ(loop.Object(1).status, ObjectStatus::kVisible);
}

TEST(Objecter3DTest, AnObjectComingBackIsReidentifiedByAppearanceAndPlace) {
  Loop loop;
  loop.Frame({Percept({0.0, 0.2, 0.025}, kBlue), Percept({0.0, -0.1, 0.025}, kRed)});
  const render::Camera ahead = loop.camera;
  loop.camera = {ahead.intrinsics, *render::LookAt({-0.45, 0.0, 0.6}, {0.05, -0.3, 0.0})};
  loop.Frame({Percept({0.0, -0.1, 0.025}, kRed)});
  ASSERT_EQ(loop.Object(1).status, ObjectStatus::kOutOfView);
  // It moved 10 cm while unseen (the user pushed it): still the same blue ball, not a new one.
  loop.camera = ahead;
  const auto back = loop.Frame({Percept({0.1, 0.2, 0.025}, kBlue), Percept({0.0, -0.1, 0.025}, kRed)});
  for (const Observation& o : back) EXPECT_NE(o.kind, ObservationKind::kAppear);
  EXPECT_EQ(loop.Object(1).status, ObjectStatus::kVisible);
  EXPECT_NEAR(loop.Object(1).body.position[0], 0.1, 1e-9);
  // A red ball where the blue one was is another object.
  const auto other = loop.Frame({Percept({0.1, 0.2, 0.025}, kBlue), Percept({0.0, -0.1, 0.025}, kRed),
                                 Percept({-0.1, 0.25, 0.025}, kRed, 0.05)});
  ASSERT_EQ(other.back().kind, ObservationKind::kAppear);
  EXPECT_EQ(loop.world.Save().next_id, 4u);
}

TEST(Objecter3DTest, AnObjectRestingOutOfViewWhereItWasSeenDoesNotTakeANeighboursSighting) {
  // Two blue balls 9 cm apart, 4.1 and 3.3 cm; the camera turns so that only the larger is in
  // view, and reads it 3.3 cm across. The smaller, resting unseen where it was last seen, kept
  // a drifting object's wide spread and took the sighting (a soak's identity swap): now only
  // the larger matches it, and the smaller stays where it was.
  Loop loop;
  const Eigen::Vector3d small_at(0.0, -0.25, 0.0165), large_at(0.0, -0.16, 0.0205);
  loop.Frame({Percept(small_at, kBlue, 0.033), Percept(large_at, kBlue, 0.041)});
  loop.Frame({Percept(small_at, kBlue, 0.033), Percept(large_at, kBlue, 0.041)});
  loop.camera = {loop.camera.intrinsics, *render::LookAt({-0.45, 0.0, 0.6}, {0.05, 0.25, 0.0})};
  loop.Frame({Percept(large_at, kBlue, 0.041)});
  ASSERT_EQ(loop.Object(1).status, ObjectStatus::kOutOfView);
  ASSERT_EQ(loop.Object(2).status, ObjectStatus::kVisible);
  for (int i = 0; i < 3; ++i) {
    for (const Observation& o : loop.Frame({Percept(large_at, kBlue, 0.033)})) {
      EXPECT_NE(o.kind, ObservationKind::kAppear);
      EXPECT_FALSE(o.object == 1 && o.position) << "the resting ball moved to its neighbour's place";
    }
    EXPECT_EQ(loop.Object(2).status, ObjectStatus::kVisible);
    EXPECT_EQ(loop.Object(1).status, ObjectStatus::kOutOfView);
    EXPECT_NEAR(loop.Object(1).body.position[1], small_at.y(), 0.003);
  }
}

TEST(Objecter3DTest, NearbyObjectsKeepTheirIdsByColour) {
  Loop loop;
  loop.Frame({Percept({0.0, 0.0, 0.015}, kRed, 0.03), Percept({0.07, 0.05, 0.015}, kBlue, 0.03)});
  // Each moves 6 cm, ending 3.5 cm from where the other was: position alone would swap them.
  const auto observations =
      loop.Frame({Percept({0.035, 0.0, 0.015}, kBlue, 0.03), Percept({0.035, 0.05, 0.015}, kRed, 0.03)});
  ASSERT_EQ(observations.size(), 2u);
  for (const Observation& o : observations) {
    ASSERT_TRUE(o.position);
    EXPECT_EQ((*o.position)[1], o.object == 1 ? 0.05 : 0.0) << "object " << o.object;
  }
}

TEST(Objecter3DTest, ARegionCutByTheBorderKeepsTheObjectSeenWithoutMovingIt) {
  Loop loop;
  loop.Frame({Percept({0.0, 0.0, 0.025}, kRed)});
  ObjectPercept cut = Percept({0.03, 0.0, 0.025}, kRed, 0.03);
  cut.partly_hidden = true;
  const auto observations = loop.Frame({cut});
  ASSERT_EQ(observations.size(), 1u);
  EXPECT_EQ(observations[0].kind, ObservationKind::kUpdate);
  EXPECT_FALSE(observations[0].position);
  EXPECT_EQ(loop.Object(1).status, ObjectStatus::kVisible);
}

TEST(Objecter3DTest, RaisingAPerceptKeepsItOnItsRayAndShrinksItAsMuchAsItNears) {
  const Eigen::Vector3d eye(-0.45, 0.0, 0.6);
  const ObjectPercept on_table = Percept({0.05, 0.1, 0.025}, kRed, 0.055, Shape::kBlock);
  const ObjectPercept raised = RaisedAlongRay(on_table, eye, 0.075);
  EXPECT_NEAR(raised.p_W.z(), 0.075, 1e-12);
  EXPECT_LT((raised.p_W - eye).cross(on_table.p_W - eye).norm(), 1e-12) << "off the region's ray";
  const double nearer = (raised.p_W - eye).norm() / (on_table.p_W - eye).norm();
  EXPECT_NEAR(nearer, (0.6 - 0.075) / (0.6 - 0.025), 1e-12);
  EXPECT_NEAR(raised.size, 0.055 * nearer, 1e-12);
  // Nothing above the camera can be on that ray in front of it.
  EXPECT_EQ(RaisedAlongRay(on_table, eye, 0.7).p_W, on_table.p_W);
}

//! A loop whose model has a 5 cm red block at (0.05, 0.1) and a 4 cm blue block resting on it.
struct PileLoop : Loop {
  PileLoop() {
    for (int i = 0; i < 2; ++i) Frame({Percept({0.05, 0.1, 0.0}, kRed, 0.05, Shape::kBlock)});
    Observation top;
    top.kind = ObservationKind::kAppear;
    top.properties = PropertiesOf(Percept(Eigen::Vector3d::Zero(), kBlue, 0.04, Shape::kBlock));
    top.position = Vec3{0.05, 0.1, 0.071};
    TickInput input;
    input.observations = {top};
    world.Step(input, events);
    for (int i = 0; i < 50; ++i) world.Step({}, events);
  }
  //! The top block's percept as vision reads it when its centre is at `centre`: on the ray
  //! through it, where that ray would put a block resting on the table.
  ObjectPercept TopSeenAt(const Eigen::Vector3d& centre) const {
    const Eigen::Vector3d eye = camera.X_WC.translation();
    const double down = (0.02 - eye.z()) / (centre.z() - eye.z());
    ObjectPercept percept = Percept(eye + down * (centre - eye), kBlue, 0.04 * down, Shape::kBlock);
    return percept;
  }
};

TEST(Objecter3DTest, ATokenOnAnotherIsSeenAtItsHeightNotBeyondItOnTheTable) {
  PileLoop loop;
  ASSERT_NEAR(loop.Object(2).body.position[2], 0.07, 0.002) << "the model's pile";
  const Eigen::Vector3d centre(0.05, 0.1, 0.07);
  ASSERT_GT((loop.TopSeenAt(centre).p_W - centre).head<2>().norm(), 0.03) << "read on the table, far beyond";
  ObjectPercept lower = Percept({0.05, 0.1, 0.025}, kRed, 0.05, Shape::kBlock);
  for (int frame = 0; frame < 5; ++frame) {
    for (const Observation& o : loop.Frame({lower, loop.TopSeenAt(centre)})) {
      EXPECT_NE(o.kind, ObservationKind::kAppear) << "frame " << frame;
    }
  }
  EXPECT_LT((ToEigen3(loop.Object(2).body.position) - centre).norm(), 0.003);
  EXPECT_EQ(loop.Object(2).status, ObjectStatus::kVisible);
  // The top token seen 8 mm along y on the pile: the model moves it there, at its height.
  const Eigen::Vector3d shifted = centre + Eigen::Vector3d(0.0, 0.008, 0.0);
  for (int frame = 0; frame < 3; ++frame) loop.Frame({lower, loop.TopSeenAt(shifted)});
  EXPECT_LT((ToEigen3(loop.Object(2).body.position) - shifted).norm(), 0.003);
}

TEST(Objecter3DTest, ATokenFallenOffAPileIsSeenOnTheTableAgain) {
  PileLoop loop;
  const Eigen::Vector3d fallen(0.05, 0.16, 0.02);
  const ObjectPercept lower = Percept({0.05, 0.1, 0.025}, kRed, 0.05, Shape::kBlock);
  for (int frame = 0; frame < 3; ++frame) loop.Frame({lower, Percept(fallen, kBlue, 0.04, Shape::kBlock)});
  EXPECT_LT((ToEigen3(loop.Object(2).body.position) - fallen).norm(), 0.003);
  EXPECT_EQ(loop.world.Save().next_id, 3u) << "the same token, not a new one";
}

TEST(Objecter3DTest, ATokenBearingAnotherKeepsItsPlaceWhatItsVisiblePartSays) {
  // Its visible part's centroid lies off its centre, away from what hides its top.
  for (const int cut_from : {0, 7}) {
    PileLoop loop;
    ObjectPercept lower = Percept({0.05, 0.088, 0.025}, kRed, 0.047, Shape::kBlock);
    ObjectPercept upper = loop.TopSeenAt({0.05, 0.1, 0.07});
    lower.cut_from = upper.cut_from = cut_from;  // cut by colour from one region, or found apart
    for (int frame = 0; frame < 3; ++frame) loop.Frame({lower, upper});
    EXPECT_NEAR(loop.Object(1).body.position[1], 0.1, 0.002) << "cut_from " << cut_from;
    EXPECT_EQ(loop.Object(1).status, ObjectStatus::kVisible);
  }
}

TEST(Objecter3DTest, OfTwoTokensCutFromOneRegionTheFartherIsNotMovedByItsPart) {
  Loop loop;
  loop.Frame({Percept({0.05, 0.1, 0.025}, kRed, 0.05, Shape::kBlock), Percept({-0.01, 0.1, 0.02}, kBlue, 0.04, Shape::kBlock)});
  loop.Frame({Percept({0.05, 0.1, 0.025}, kRed, 0.05, Shape::kBlock), Percept({-0.01, 0.1, 0.02}, kBlue, 0.04, Shape::kBlock)});
  // Seen from the robot's side, the blue block hides the red's near edge: the red's part sits
  // 6 mm farther on, its size within the 12% a whole region may differ by.
  ObjectPercept farther = Percept({0.056, 0.1, 0.025}, kRed, 0.046, Shape::kBlock);
  ObjectPercept nearer = Percept({-0.01, 0.1, 0.02}, kBlue, 0.04, Shape::kBlock);
  farther.cut_from = nearer.cut_from = 3;
  for (int frame = 0; frame < 3; ++frame) loop.Frame({farther, nearer});
  EXPECT_NEAR(loop.Object(1).body.position[0], 0.05, 0.002);
  // Found as a region of its own, the same part is the whole object, and moves it.
  farther.cut_from = nearer.cut_from = 0;
  for (int frame = 0; frame < 3; ++frame) loop.Frame({farther, nearer});
  EXPECT_NEAR(loop.Object(1).body.position[0], 0.056, 0.002);
}

TEST(Objecter3DTest, SameFramesSameDecisions) {
  const auto run = [] {
    Loop loop;
    std::vector<Observation> all;
    for (int i = 0; i < 20; ++i) {
      const double x = 0.01 * i;
      auto o = loop.Frame({Percept({x, 0.0, 0.025}, kRed), Percept({0.0, 0.2 - x, 0.025}, kBlue)});
      all.insert(all.end(), o.begin(), o.end());
    }
    return all;
  };
  EXPECT_EQ(run(), run());
}

}  // namespace
}  // namespace simrip
