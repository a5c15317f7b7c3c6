// SimRip — one placement trial: the table, the grasp and lift, the put, the truth's verdict.
#include "soak/placement_trials.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include "control/arm_controller.hpp"
#include "control/procedures.hpp"
#include "plant/plant.hpp"
#include "robot/arm_model.hpp"
#include "soak/plant_trial.hpp"
#include "tabletop/placement.hpp"

namespace simrip {
namespace {

//! s the plant runs after the put, the arm held, for the token to settle.
constexpr double kSettle = 1.0;
//! The user's eye, across the table; its y is drawn per table.
constexpr double kUserEyeX = 0.8;

class Table {
 public:
  Table(Placement placement, std::uint64_t seed) : random_(seed) {
    const Eigen::Vector2d at(Uniform(-0.28, 0.02), Uniform(-0.2, 0.2));
    reference = Token(placement != Placement::kOn && Coin(), Uniform(0.04, 0.06), at);  // on stands on a block
    held = Token(Coin(), Uniform(0.03, 0.05), at + Toward(Uniform(0, 360)) * Uniform(0.12, 0.16));
    if (placement == Placement::kBetween) {
      // Room for the held token and 2.5-4 cm each side, for fingers opening along the line,
      // whichever way the line runs: the half diagonals of the two.
      const double apart = std::numbers::sqrt2 * (reference.size.x() + held.size.x()) / 2.0 + Uniform(0.025, 0.04);
      second = Token(Coin(), Uniform(0.03, 0.05), at + Toward(Uniform(30, 150)) * 2.0 * apart);
    }
    Eigen::Vector2d aside;
    const auto clear = [&](const std::optional<PlantObjectSpec>& token) {
      return !token || (token->position.head<2>() - aside).norm() >= 0.14;
    };
    do {
      aside = {Uniform(kWorkspaceXMin + 0.03, kWorkspaceXMax - 0.03), Uniform(-0.4, 0.4)};
    } while (!clear(reference) || !clear(held) || !clear(second));
    bystander = Token(Coin(), 0.04, aside);
    user_view = Coin();
    viewer = user_view ? Eigen::Vector2d(kUserEyeX, Uniform(-0.2, 0.2)) : Eigen::Vector2d(ArmModel::Ripley().base.head<2>());
  }

  //! The model's belief of a token: the truth off by up to 2 mm.
  NamedOutline Believed(const PlantObjectSpec& spec, std::string name) {
    const Eigen::Vector2d off(Uniform(-0.002, 0.002), Uniform(-0.002, 0.002));
    return {{spec.position.head<2>() + off, spec.size.head<2>(), spec.shape == PlantShape::kBall}, std::move(name)};
  }

  PlantObjectSpec held, reference, bystander;
  std::optional<PlantObjectSpec> second;
  bool user_view = false;
  Eigen::Vector2d viewer;

 private:
  double Uniform(double low, double high) { return std::uniform_real_distribution<double>(low, high)(random_); }
  bool Coin() { return Uniform(0, 1) < 0.5; }
  static Eigen::Vector2d Toward(double degrees) {
    const double a = degrees * std::numbers::pi / 180.0;
    return {std::cos(a), std::sin(a)};
  }
  static PlantObjectSpec Token(bool ball, double size, const Eigen::Vector2d& at) {
    return {ball ? "blue ball" : "blue block", ball ? PlantShape::kBall : PlantShape::kBlock, Eigen::Vector3d::Constant(size),
            0.15, {"blue", {30, 30, 200}}, Eigen::Vector3d(at.x(), at.y(), size / 2.0)};
  }

  std::mt19937_64 random_;
};

std::vector<TrueObject> TrueObjects(const PlantTruth& truth) {
  std::vector<TrueObject> objects;
  for (int i = 0; i < truth.object_count(); ++i) {
    const PlantObjectSpec& spec = truth.object_spec(i);
    objects.push_back({i, spec.name, spec.shape == PlantShape::kBall ? "ball" : "block", spec.size, spec.colour.name, spec.mass});
  }
  return objects;
}

std::vector<TruePose> TruePoses(const PlantTruth& truth) {
  std::vector<TruePose> poses;
  for (int i = 0; i < truth.object_count(); ++i) poses.push_back({truth.object(i).position, truth.object(i).orientation});
  return poses;
}

}  // namespace

PlacementTrial RunPlacementTrial(Placement placement, std::uint64_t seed) {
  Table table(placement, seed);
  Plant plant(TrialPlantConfig(seed));
  PlacementCase put{placement, plant.AddObject(table.held), plant.AddObject(table.reference), -1,
                    table.held.position.head<2>(), table.viewer};
  if (table.second) put.second = plant.AddObject(*table.second);
  plant.AddObject(table.bystander);
  ArmController controller(plant.config().arm, plant.sensors());
  Skills skills(controller);
  const PlantTruth truth(plant);

  PlacementScene scene;
  scene.references.push_back(table.Believed(table.reference, "o2"));
  if (table.second) scene.references.push_back(table.Believed(*table.second, "o3"));
  scene.around.push_back(table.Believed(table.bystander, "o4"));
  scene.viewer = table.viewer;
  scene.viewer_name = table.user_view ? "the user" : "the robot";
  std::vector<Footprint> around;
  for (const NamedOutline& other : scene.references) around.push_back({other.outline.centre, other.outline.size});
  around.push_back({scene.around.front().outline.centre, scene.around.front().outline.size});
  // The tokens rest on the table, in the order of `around`.
  std::vector<Standing> standing;
  std::vector<const PlantObjectSpec*> specs{&table.reference};
  if (table.second) specs.push_back(&*table.second);
  specs.push_back(&table.bystander);
  for (std::size_t i = 0; i < around.size(); ++i) standing.push_back({around[i], specs[i]->size.z()});
  skills.KnowSurroundings(standing);
  const NamedOutline held = table.Believed(table.held, "o1");
  const Eigen::Vector3d held_at(held.outline.centre.x(), held.outline.centre.y(), table.held.size.z() / 2.0);

  PlacementTrial trial;
  if (std::string why = RunToEnd(plant, *skills.Grasp(held_at, table.held.size, 1.0, around)); !why.empty()) {
    trial.failed = "grasp: " + why;
    return trial;
  }
  if (std::string why = RunToEnd(plant, *skills.Lift(0.08)); !why.empty()) {
    trial.failed = "lift: " + why;
    return trial;
  }
  scene.held = {{skills.holding()->picked_at.head<2>(), skills.holding()->size.head<2>(), held.outline.round}, "o1"};
  const auto spot = PlacementSpot(placement, scene, CheckOf(skills, standing));
  if (!spot) {
    trial.refused = spot.error();
    return trial;
  }
  const double floor = placement == Placement::kOn ? table.reference.size.z() : 0.0;
  const std::int64_t from_step = plant.sensors().tick;
  if (std::string why = RunToEnd(plant, *skills.Put({spot->x(), spot->y(), floor + table.held.size.z() / 2.0})); !why.empty()) {
    trial.failed = "put: " + why;
  }
  trial.put_seconds = static_cast<double>(plant.sensors().tick - from_step) * kControlPeriodSeconds;
  const int settle = static_cast<int>(kSettle / kControlPeriodSeconds);
  for (int i = 0; i < settle; ++i) plant.Step(controller.Tick(plant.sensors()));
  for (const PlantContact& contact : truth.contacts()) {
    if (contact.last_step < from_step || contact.object == put.held) continue;
    trial.strikes.push_back("the " + std::string(ContactPartName(contact.part)) + " struck " + truth.object_spec(contact.object).name +
                            " " + std::to_string(contact.object) + " at step " + std::to_string(contact.first_step));
  }
  trial.verdict = JudgePlacement(put, TrueObjects(truth), TruePoses(truth));
  return trial;
}

}  // namespace simrip
