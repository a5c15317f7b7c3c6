// SimRip — "grounding": the scene for "touch the heavy blue block that was on my left". Six
// objects, named for tests and clients: three look-alike 4 cm blue blocks, "heavy blue" (A,
// 0.18–0.25 kg), "light blue" (B, 0.05–0.1 kg) and "other heavy blue" (C, 0.18–0.25 kg); a
// heavy "red block" of their size, a "blue ball" and a "green ball". The user sits near the
// robot's right end of the far side (seat y ≈ −0.58); the robot glances at their face, so the
// model learns where the head is, then watches the table; 4 s in the user walks to the other
// end (y ≈ +0.58); the robot glances at them again and watches the table to the end, every
// object in view. Nothing touches the objects.
//
// The model takes the user to face the table centre (query/viewer.hpp), so each seat's
// left/right dividing line runs through W's origin, and those of seats ±s split the table into
// four wedges. The wedge along −x (toward the robot) was on the user's left before the move and
// is on their right after it: A, B, the red block and the blue ball lie there, A and B in a row
// along x (the fingers close across y, so a neighbour along x never meets them; the seed picks
// which is nearer the robot), the red block and the ball to either side behind them (the seed
// picks which side). The wedge along +x swaps the other way: C lies there, just past the
// table's centre (C needs x ≥ 8 cm to stay 5 cm from both lines). The green ball lies toward
// −y, on the user's left at both seats. Every object keeps ≥ 5 cm from both dividing lines, well
// past the relations' 2 cm dead band and the model's ≈ 1 cm error. So the heavy blue block that
// was on the user's left is A alone: B is as blue and was as far left but light, and C is
// heavy and blue but on the left only now. The layout is as compact along x as that allows:
// the camera's short image side lies along x, and from the final look everything just fits.
#include "plant/scenarios/layout.hpp"
#include "plant/scenarios/scenario_factories.hpp"
#include "plant/scenarios/scene_actions.hpp"

namespace simrip {
namespace {

constexpr double kEdge = 0.04;  //!< every block's edge and the blue ball's diameter
constexpr double kSeat = 0.58;  //!< |y| of both seats before jitter; the far side ends at 0.6
constexpr double kHeadHeight = 0.35;  //!< UserSpec's head_z: where the robot looks to see the face

double Uniform(std::mt19937_64& random, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(random);
}

}  // namespace

Scene GroundingScene(std::uint64_t seed) {
  std::mt19937_64 random = LayoutRandom(seed);
  const double seat_before = -kSeat + Jitter(random, 0.02), seat_after = kSeat + Jitter(random, 0.02);
  const bool heavy_nearer = std::bernoulli_distribution(0.5)(random);
  const bool red_on_plus_y = std::bernoulli_distribution(0.5)(random);
  // Each object's y is drawn before its x: the order that fixes the layout a seed gives.
  const double near_y = Jitter(random, 0.006), near_x = -0.1 + Jitter(random, 0.004);
  const double far_y = Jitter(random, 0.006), far_x = -0.2 + Jitter(random, 0.004);
  const double red_y = (red_on_plus_y ? 0.092 : -0.092) + Jitter(random, 0.004), red_x = -0.235 + Jitter(random, 0.004);
  const double ball_y = (red_on_plus_y ? -0.092 : 0.092) + Jitter(random, 0.004), ball_x = -0.235 + Jitter(random, 0.004);
  const double other_y = Jitter(random, 0.005), other_x = 0.105 + Jitter(random, 0.005);
  const double green_y = -0.19 + Jitter(random, 0.01), green_x = -0.1 + Jitter(random, 0.01);
  const double heavy = Uniform(random, 0.18, 0.25), light = Uniform(random, 0.05, 0.1);
  const double other_heavy = Uniform(random, 0.18, 0.25), red_heavy = Uniform(random, 0.18, 0.25);
  Scene scene;
  scene.seat = seat_before;
  scene.look_at = {0.75, seat_before, kHeadHeight};
  scene.objects = {
      TokenBlock("heavy blue", "blue", kEdge, heavy, heavy_nearer ? near_x : far_x, heavy_nearer ? near_y : far_y),
      TokenBlock("light blue", "blue", kEdge, light, heavy_nearer ? far_x : near_x, heavy_nearer ? far_y : near_y),
      TokenBlock("other heavy blue", "blue", kEdge, other_heavy, other_x, other_y),
      TokenBlock("red block", "red", kEdge, red_heavy, red_x, red_y),
      TokenBall("blue ball", "blue", kEdge, 0.05, ball_x, ball_y),
      TokenBall("green ball", "green", 0.05, 0.05, green_x, green_y),
  };
  // Found by trial: from here the camera holds every object whole, after either glance.
  const Eigen::Vector3d table{-0.07, 0.0, 0.0};
  // The first glance and look end by 2 s; the walk runs 4–6.5 s; the second glance, queued once
  // the user has sat down, ends at 7.8 s and the last look at 9.8 s, leaving the robot idle.
  scene.actions = {
      MoveSeat(seat_after, 2.5, 4.0),
      RobotWait(1.0),
      LookAt(table),
      LookAt({0.75, seat_after, kHeadHeight}, 6.8),
      RobotWait(1.0, 6.8),
      LookAt(table, 6.8),
  };
  return scene;
}

}  // namespace simrip
