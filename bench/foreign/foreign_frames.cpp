// SimRip bench — test frames from another renderer (scripts/foreign_frames): a tabletop
// snapshot from the plant written as a POV-Ray scene seen by the robot's head camera, with a
// manifest for `simrip ingest` that holds the frame still for a while, and the truth beside it.
#include <filesystem>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bench/foreign/pov_scene.hpp"
#include "plant/true_drawing.hpp"
#include "soak/random_tabletop.hpp"
#include "tabletop/scenario_registry.hpp"

namespace {

using simrip::PlantTruth;

//! The true tokens after the snapshot, each with whether its centre is 20 px inside the frame.
nlohmann::json Truth(const PlantTruth& truth, const simrip::render::Camera& camera) {
  nlohmann::json objects = nlohmann::json::array();
  for (int i = 0; i < truth.object_count(); ++i) {
    const simrip::PlantObjectSpec& spec = truth.object_spec(i);
    const simrip::ObjectTruth object = truth.object(i);
    const auto uv = simrip::render::Project(camera, object.position);
    constexpr double kMargin = 20.0;
    const bool in_view = uv && uv->x() >= kMargin && uv->y() >= kMargin &&
                         uv->x() <= camera.intrinsics.width - 1 - kMargin &&
                         uv->y() <= camera.intrinsics.height - 1 - kMargin;
    objects.push_back({{"name", spec.name},
                       {"shape", spec.shape == simrip::PlantShape::kBall ? "ball" : "block"},
                       {"size", {spec.size.x(), spec.size.y(), spec.size.z()}},
                       {"colour", spec.colour.name},
                       {"position", {object.position.x(), object.position.y(), object.position.z()}},
                       {"in_view", in_view}});
  }
  return {{"objects", objects}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"SimRip foreign frames: a plant snapshot as a POV-Ray scene, an ingest manifest and the truth"};
  std::string scenario;
  std::uint64_t soak_seed = 0;
  double settle = 1.0;
  int frames = 20;
  std::vector<double> light_colour{1.0, 1.0, 1.0}, light_at{0.25, 0.35, 1.6};
  simrip::bench::PovLight light;
  std::filesystem::path out;
  auto* named = app.add_option("--scenario", scenario, "a built-in tabletop scenario");
  app.add_option("--soak-tabletop", soak_seed, "or the soak's random tabletop of this seed")->excludes(named);
  app.add_option("--settle", settle, "seconds the plant runs before the snapshot")->check(CLI::NonNegativeNumber);
  app.add_option("--frames", frames, "manifest lines, 10 a second, all showing the snapshot")->check(CLI::PositiveNumber);
  app.add_option("--light-colour", light_colour, "the light's linear RGB, 0 to 1")->expected(3)->check(CLI::Range(0.0, 1.0));
  app.add_option("--light-at", light_at, "the point light's position, W metres")->expected(3);
  app.add_option("--ambient", light.ambient, "share of light every surface gets")->check(CLI::Range(0.0, 1.0));
  app.add_option("--specular", light.specular, "highlight strength")->check(CLI::Range(0.0, 1.0));
  app.add_option("--area-light", light.area_size, "side of a square area light, m (0: hard shadows)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--out", out, "the folder to write scene.pov, manifest.jsonl and truth.json into")->required();
  CLI11_PARSE(app, argc, argv);
  if (scenario.empty() && soak_seed == 0) {
    std::cerr << "give --scenario NAME or --soak-tabletop SEED\n";
    return 2;
  }
  const simrip::Scene scene = scenario.empty() ? simrip::RandomTabletop(soak_seed) : [&] {
    const simrip::CatalogEntry* entry = simrip::FindScenario(scenario);
    if (!entry || !entry->lay_out) throw std::invalid_argument("no tabletop scenario named " + scenario);
    return entry->lay_out(1);
  }();
  light.colour = {light_colour[0], light_colour[1], light_colour[2]};
  light.position_W = {light_at[0], light_at[1], light_at[2]};

  simrip::TabletopScenario tabletop(scene, 1);
  tabletop.RunUntil(settle);
  const simrip::Plant& plant = tabletop.plant();
  const PlantTruth truth(plant);
  const simrip::ArmModel& arm = plant.config().arm;
  const simrip::render::Camera camera{simrip::render::IntrinsicsFromHorizontalFov(640, 480, arm.camera.horizontal_fov),
                                      truth.camera_pose()};
  std::filesystem::create_directories(out);
  std::ofstream(out / "scene.pov") << simrip::bench::PovScene(simrip::TrueDrawing(plant), camera, light);
  std::ofstream(out / "truth.json") << Truth(truth, camera).dump(2) << "\n";
  const simrip::JointVector joints = truth.joint_angles();
  std::ofstream manifest(out / "manifest.jsonl");
  for (int i = 0; i < frames; ++i) {
    nlohmann::json line{{"image", "frame.png"}, {"t", 0.1 * i}, {"joints", std::vector<double>(joints.begin(), joints.end())}};
    manifest << line.dump() << "\n";
  }
  return 0;
}
