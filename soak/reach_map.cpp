#include "soak/reach_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "evaluation/command_score.hpp"
#include "evaluation/truth_file.hpp"
#include "evaluation/visibility.hpp"
#include "plant/scenarios/layout.hpp"
#include "plant/truth_log.hpp"
#include "soak/command_mix.hpp"
#include "soak/soak_session.hpp"

namespace simrip {
namespace {

using nlohmann::json;

constexpr double kFindRadius = 0.05;  //!< m: the model object standing for the token lies this near it

Scene TokenAt(const Eigen::Vector2d& at) {
  Scene scene;
  char name[64];
  std::snprintf(name, sizeof name, "reach_%+.2f_%+.2f", at.x(), at.y());
  scene.name = name;
  scene.description = "one token for the reach map";
  scene.seconds = 1.0;
  scene.look_at = {at.x(), at.y(), 0.0};
  scene.objects = {TokenBlock("token", "blue", kReachTokenEdge, 0.1, at.x(), at.y())};
  return scene;
}

std::int64_t LatestTick(SoakSession& session) {
  return std::llround(session.Get("/v1/health")["t_latest"].get<double>() * 100.0);
}

//! Posts `body`; the outcome, and the ticks it spans in `from` and `to`.
ActOutcome Carry(SoakSession& session, const json& body, std::int64_t& from, std::int64_t& to) {
  from = LatestTick(session);
  const Response response = session.Command(body);
  to = LatestTick(session);
  const json answer = json::parse(response.body);
  ActOutcome outcome;
  if (response.status != 200) {
    outcome.why = "refused: " + answer["error"]["message"].get<std::string>();
    return outcome;
  }
  outcome.ok = answer.value("outcome", "") == "succeeded";
  if (!outcome.ok) outcome.why = answer.value("reason", answer.value("outcome", ""));
  outcome.seconds = answer.value("t_end", 0.0) - answer.value("t_start", 0.0);
  return outcome;
}

void JudgeLook(ReachPoint& point, TruthFile& truth, std::int64_t tick) {
  if (!point.look.ok) return;
  const TruthScene scene = PlantTruthScene();
  const auto robot = truth.RobotAt(tick);
  if (!robot) throw std::runtime_error("the truth has no robot at tick " + std::to_string(tick));
  const Eigen::Vector3d axis = TrueCameraPose(scene, *robot).linear().col(2);
  point.look_off_vertical = std::acos(std::clamp(-axis.z(), -1.0, 1.0));
  const int pixels = VisiblePixels(scene, truth.objects(), truth.PosesAt(tick), *robot).front();
  char why[96];
  if (pixels < kSeenPixels) {
    std::snprintf(why, sizeof why, "the token is not in view (%d pixels)", pixels);
  } else if (point.look_off_vertical > kMaxLookOffVertical) {
    std::snprintf(why, sizeof why, "cannot turn the camera to it: %.0f degrees off vertical",
                  point.look_off_vertical * 180.0 / M_PI);
  } else {
    return;
  }
  point.look = {false, why, point.look.seconds};
}

//! The act on the model object `id`, right when the truth's contacts bear it out.
ActOutcome Act(SoakSession& session, TruthFile& truth, const std::string& action, const std::string& id) {
  std::int64_t from = 0, to = 0;
  ActOutcome outcome = Carry(session, {{"action", action}, {"object", id}}, from, to);
  ScoredCommand scored;
  scored.action = action;
  scored.target = 0;
  scored.succeeded = outcome.ok;
  scored.refused = !outcome.ok;
  const CommandScore score = ScoreCommand(scored, truth.Contacts(from + 1, to), truth.objects());
  if (outcome.ok && !score.right) outcome = {false, score.why, outcome.seconds};
  return outcome;
}

//! The model object standing for the token at `at`, or "".
std::string ModelIdNear(SoakSession& session, const Eigen::Vector2d& at) {
  for (const ModelObject& object : ModelObjects(session.Get("/v1/objects?t=latest"))) {
    if ((object.position.head<2>() - at).norm() <= kFindRadius) return object.id;
  }
  return "";
}

}  // namespace

ReachPoint MapReachAt(const Eigen::Vector2d& at, const std::filesystem::path& folder) {
  const Scene scene = TokenAt(at);
  const std::filesystem::path episode = folder / (scene.name + ".db");
  SoakSession session(scene, 1, episode);
  auto truth = TruthFile::Open(TruthPathFor(episode));
  if (!truth) throw std::runtime_error(truth.error());
  ReachPoint point;
  point.at = at;
  std::int64_t from = 0, to = 0;
  point.look = Carry(session, {{"action", "look_at"}, {"point", {at.x(), at.y(), 0.0}}}, from, to);
  JudgeLook(point, *truth, to);
  const std::string id = ModelIdNear(session, at);
  if (id.empty()) {
    point.touch.why = point.grasp.why = "the model has no object there";
  } else {
    point.touch = Act(session, *truth, "touch", id);
    point.grasp = Act(session, *truth, "grasp", id);
  }
  session.Finish();
  return point;
}

std::vector<Eigen::Vector2d> ReachGrid(double x_min, double x_max, double y_max, double step) {
  std::vector<Eigen::Vector2d> points;
  const int columns = static_cast<int>(std::floor((x_max - x_min) / step + 1e-6));
  const int half_rows = static_cast<int>(std::floor(y_max / step + 1e-6));
  for (int i = 0; i <= columns; ++i) {
    for (int j = -half_rows; j <= half_rows; ++j) points.emplace_back(x_min + i * step, j * step);
  }
  return points;
}

}  // namespace simrip
