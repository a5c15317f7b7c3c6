#include "soak/soak_run.hpp"

#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <random>
#include <stdexcept>
#include <thread>

#include "evaluation/command_score.hpp"
#include "evaluation/matching.hpp"
#include "evaluation/reach.hpp"
#include "evaluation/truth_file.hpp"
#include "evaluation/visibility.hpp"
#include "plant/truth_log.hpp"
#include "soak/command_mix.hpp"
#include "soak/placement_judge.hpp"
#include "soak/random_tabletop.hpp"
#include "soak/soak_session.hpp"

namespace simrip {
namespace {

using nlohmann::json;

constexpr double kTicksPerSecond = 100.0;  //!< the model's 10 ms tick

bool OnTable(const TruePose& pose, const TruthScene& scene) {
  const Eigen::Vector3d& p = pose.position;
  return p.z() > -0.005 && std::abs(p.x()) <= scene.table_size.x() / 2.0 && std::abs(p.y()) <= scene.table_size.y() / 2.0;
}

std::int64_t TickOf(double seconds) { return std::llround(seconds * kTicksPerSecond); }

//! The model and the truth side by side at the latest committed tick.
struct Picture {
  std::int64_t tick = 0;
  std::vector<ModelObject> model;
  std::string held;  //!< the model's: what the robot holds, or ""
  std::vector<TruePose> poses;
  std::vector<int> pixels;  //!< each true object's in the head camera's image
  Matching matching;        //!< true objects to `model`
};

Picture TakePicture(SoakSession& session, TruthFile& truth, const TruthScene& scene) {
  Picture picture;
  picture.tick = TickOf(session.Get("/v1/health")["t_latest"].get<double>());
  picture.model = ModelObjects(session.Get("/v1/objects?t=latest"));
  const json robot = session.Get("/v1/world?t=latest")["robot"];
  if (robot.is_object() && robot["holding"].is_string()) picture.held = robot["holding"];
  picture.poses = truth.PosesAt(picture.tick);
  const auto arm = truth.RobotAt(picture.tick);
  if (!arm) throw std::runtime_error("the truth has no robot at tick " + std::to_string(picture.tick));
  picture.pixels = VisiblePixels(scene, truth.objects(), picture.poses, *arm);
  std::vector<Eigen::Vector3d> true_positions, model_positions;
  for (const TruePose& pose : picture.poses) true_positions.push_back(pose.position);
  for (const ModelObject& object : picture.model) model_positions.push_back(object.position);
  picture.matching = MatchOneToOne(true_positions, model_positions);
  return picture;
}

//! The true object the model object `id` stands for in `picture`, or -1.
int TrueOf(const Picture& picture, const std::string& id) {
  for (std::size_t m = 0; m < picture.model.size(); ++m) {
    if (picture.model[m].id == id) return picture.matching.TrueOf(static_cast<int>(m));
  }
  return -1;
}

//! A long wait, halted by a stop once the robot has it in hand: the stop's answer, and the
//! wait's in `halted`.
Response WaitThenStop(SoakSession& session, const json& wait, Response& halted) {
  auto waiting = std::async(std::launch::async, [&session, &wait] { return session.Command(wait); });
  while (!session.robot().InHand() || session.robot().Pending()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  Response stopped = session.Command({{"action", "stop"}});
  halted = waiting.get();
  return stopped;
}

//! Points to look at before the commands so the model knows every token of `spread`: a vantage
//! above (robot/vantage.hpp) takes in about 0.40 × 0.55 m of the table, the tokens' footprints
//! reach 0.05 m past their centres' area. None where the start's watch takes in the whole area.
std::vector<Eigen::Vector3d> SurveyPoints(const TabletopSpread& spread) {
  constexpr double kViewX = 0.40, kViewY = 0.55, kFootprints = 0.10;
  const int nx = static_cast<int>(std::ceil((spread.x_max - spread.x_min + kFootprints) / kViewX));
  const int ny = static_cast<int>(std::ceil((2.0 * spread.y_max + kFootprints) / kViewY));
  std::vector<Eigen::Vector3d> points;
  if (nx * ny <= 1) return points;
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      points.emplace_back(spread.x_min + (i + 0.5) * (spread.x_max - spread.x_min) / nx,
                          -spread.y_max + (j + 0.5) * 2.0 * spread.y_max / ny, 0.0);
    }
  }
  return points;
}

void Survey(SoakSession& session, const TabletopSpread& spread) {
  for (const Eigen::Vector3d& p : SurveyPoints(spread)) {
    const Response r = session.Command({{"action", "look_at"}, {"point", {p.x(), p.y(), p.z()}}});
    if (r.status != 200 || json::parse(r.body).value("outcome", "") != "succeeded") {
      throw std::runtime_error("the soak's survey look at (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) +
                               ") failed: " + r.body);
    }
  }
}

CommandRecord Carry(SoakSession& session, const PlannedCommand& planned) {
  CommandRecord record;
  record.action = planned.action;
  record.body = planned.body.dump() + (planned.action == "stop" ? " then stop" : "");
  const auto start = std::chrono::steady_clock::now();
  Response halted;
  const Response response = planned.action == "stop" ? WaitThenStop(session, planned.body, halted) : session.Command(planned.body);
  record.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  record.status = response.status;
  const json answer = json::parse(response.body);
  if (response.status != 200) {
    record.answer = answer["error"]["code"];
    record.reason = answer["error"]["message"];
    return record;
  }
  const json& outcome = planned.action == "stop" ? json::parse(halted.body) : answer;
  record.answer = outcome.value("outcome", "");
  record.reason = outcome.value("reason", "");
  record.episode_seconds = outcome.value("t_end", 0.0) - outcome.value("t_start", 0.0);
  return record;
}

//! The true object in the fingers at `tick`, or -1: the truth's, not the model's, so a model
//! that lost track of what it holds does not make the carry look like a collision.
int HeldInTruth(TruthFile& truth, std::int64_t tick) {
  for (const TrueContact& contact : truth.Contacts(tick - 1, tick)) {
    if (contact.part == "finger") return contact.object;
  }
  return -1;
}

//! Where each true token was when the robot last picked it up (a grasp that succeeded).
using PickedAt = std::map<int, Eigen::Vector2d>;

//! A put relative to other objects, judged where the truth has the object once it has settled
//! (the put ends with a look and a dwell). A refusal for want of a spot (cannot_place) is
//! counted apart: the truth alone cannot say whether a spot was there. One on a covered
//! object (object_covered) is right when the truth has something on it.
void JudgePut(CommandRecord& record, const PlannedCommand& planned, const Picture& before, const Picture& after,
              int held, const PickedAt& picked_at, TruthFile& truth, const ArmModel& arm) {
  record.placement = planned.placement;
  if (record.answer == "cannot_place") {
    record.right = true;
    record.why.clear();
    return;
  }
  const int reference = TrueOf(before, planned.target);
  if (record.answer == "object_covered") {
    // On an object something else stands on: right when the truth has it covered too.
    record.right = reference >= 0 && CoveredInTruth(before.poses, truth.objects(), reference);
    record.why = record.right ? "" : "refused: the truth has nothing on it";
    return;
  }
  const int second = planned.second.empty() ? -1 : TrueOf(before, planned.second);
  if (record.answer != "succeeded" || held < 0 || reference < 0 || (!planned.second.empty() && second < 0)) return;
  const auto picked = picked_at.find(held);
  const Eigen::Vector2d was = picked != picked_at.end() ? picked->second : Eigen::Vector2d(before.poses[held].position.head<2>());
  const PlacementCase put{*ParsePlacement(planned.placement), held, reference, second, was, arm.base.head<2>()};
  const PlacementVerdict verdict = JudgePlacement(put, truth.objects(), after.poses);
  record.set_down = true;
  record.placement_kept = verdict.right;
  record.placement_error = verdict.error;
  if (!verdict.right && record.right) {
    record.right = false;
    record.why = "placement: " + verdict.why;
  }
}

//! Scores the command by the truth's contacts between `before` and `after`, and a put relative
//! to others by where it left the object.
void Score(CommandRecord& record, const PlannedCommand& planned, const Picture& before, const Picture& after,
           TruthFile& truth, const ArmModel& arm, PickedAt& picked_at) {
  ScoredCommand scored;
  scored.action = planned.action == "stop" ? "wait" : planned.action;
  scored.target = planned.action == "put" ? -1 : TrueOf(before, planned.target);
  if (scored.target >= 0 && (scored.action == "touch" || scored.action == "grasp" || scored.action == "weigh")) {
    const ReachAct act = scored.action == "touch" ? ReachAct::kTouch : ReachAct::kTopGrasp;
    scored.within_reach = ReachableFromAbove(arm, before.poses[scored.target].position,
                                             truth.objects()[scored.target].size, act);
    record.out_of_reach = !scored.within_reach;
    scored.covered = CoveredInTruth(before.poses, truth.objects(), scored.target);
  }
  scored.held = HeldInTruth(truth, before.tick);
  scored.refused = record.status != 200;
  // A stop's wait ends "stopped", as it should: the stop succeeded when the wait was halted.
  scored.succeeded = record.status == 200 && (record.answer == "succeeded" || planned.action == "stop");
  const std::vector<TrueUserTouch> on_user = truth.UserTouches(before.tick + 1, after.tick);
  std::set<std::int64_t> touch_ticks;
  for (const TrueUserTouch& touch : on_user) touch_ticks.insert(touch.tick);
  record.user_touch_ticks = static_cast<int>(touch_ticks.size());
  record.user_struck_ticks = static_cast<int>(TicksTheRobotStruck(on_user).size());
  scored.struck_user = record.user_struck_ticks > 0;
  const CommandScore score = ScoreCommand(scored, truth.Contacts(before.tick + 1, after.tick), truth.objects());
  record.right = score.right;
  record.why = score.why;
  if (!planned.placement.empty()) JudgePut(record, planned, before, after, scored.held, picked_at, truth, arm);
  if (scored.action == "grasp" && record.answer == "succeeded" && scored.target >= 0) {
    picked_at[scored.target] = before.poses[scored.target].position.head<2>();
  }
}

//! The model against the truth after a command: one-to-one matches, ghosts, identities, deletions.
void Measure(CommandRecord& record, const Picture& after, const TruthScene& scene,
             std::map<std::string, int>& true_of_model, SoakRun& run) {
  record.ghosts = static_cast<int>(after.matching.unmatched_model.size());
  std::map<int, std::string> model_of_true;
  for (const auto& [t, m] : after.matching.pairs) model_of_true[t] = after.model[m].id;
  for (std::size_t t = 0; t < after.poses.size(); ++t) {
    if (!OnTable(after.poses[t], scene)) continue;
    ++record.on_table;
    const auto matched = model_of_true.find(static_cast<int>(t));
    if (matched != model_of_true.end()) {
      ++record.matched;
      const Eigen::Vector3d& believed = after.model[after.matching.ModelOf(static_cast<int>(t))].position;
      if (after.pixels[t] >= kSeenPixels) run.belief_errors.push_back((believed - after.poses[t].position).norm());
    }
  }
  std::map<std::string, bool> present;
  for (const ModelObject& object : after.model) present[object.id] = true;
  for (auto& [id, t] : true_of_model) {
    if (present.contains(id) || !OnTable(after.poses[t], scene)) continue;
    ++(model_of_true.contains(t) ? record.renewed : record.wrongly_gone);
  }
  for (const auto& [t, id] : model_of_true) {
    const auto known = true_of_model.find(id);
    if (known != true_of_model.end() && known->second != t) ++record.switches;
    true_of_model[id] = t;
  }
  std::erase_if(true_of_model, [&](const auto& entry) { return !present.contains(entry.first); });
  const int held = TrueOf(after, after.held);
  if (!after.held.empty()) {
    for (const ModelObject& object : after.model) {
      if (object.id == after.held && held >= 0) run.held_errors.push_back((object.position - after.poses[held].position).norm());
    }
  }
}

//! Tokens that were on the table in `before` and are not in `after`, with the model object that
//! stood for each just before and where the model had it last.
void NoteLeavingTheTable(const Picture& before, const Picture& after, const TruthScene& scene, TruthFile& truth,
                         SoakRun& run) {
  for (std::size_t t = 0; t < after.poses.size(); ++t) {
    if (!OnTable(before.poses[t], scene) || OnTable(after.poses[t], scene)) continue;
    PushedOff off;
    off.object = static_cast<int>(t);
    off.off_tick = after.tick;
    for (std::int64_t tick = before.tick; tick <= after.tick; tick += 10) {
      if (OnTable(truth.PosesAt(tick)[t], scene)) continue;
      off.off_tick = tick;
      break;
    }
    const int m = before.matching.ModelOf(off.object);
    if (m >= 0) {
      off.model_id = before.model[m].id;
      off.believed = before.model[m].position;
      // Where the model last had it: the hand that pushed it may have carried it in the model.
      for (const ModelObject& object : after.model) {
        if (object.id == off.model_id) off.believed = object.position;
      }
    }
    run.pushed_off.push_back(std::move(off));
  }
}

//! When the robot first looked, up to `after`, where each token that left the table was
//! believed; and which of the ghosts in `after` stand for such a token the model could not yet
//! have judged gone (the pushed-off measure judges those).
void NoteLooksThere(const Picture& before, const Picture& after, const TruthScene& scene, TruthFile& truth,
                    SoakRun& run, CommandRecord& record) {
  for (PushedOff& off : run.pushed_off) {
    if (off.model_id.empty()) continue;
    if (off.look_tick < 0) off.look_tick = FirstLookAt(truth, scene, off.believed, std::max(off.off_tick, before.tick), after.tick);
    const bool awaiting = off.look_tick < 0 || after.tick - off.look_tick < TickOf(kNoticeSeconds);
    for (const int m : after.matching.unmatched_model) record.awaiting_look += awaiting && after.model[m].id == off.model_id;
  }
}

//! When the model judged each token that left the table gone.
void TimeTheNotices(SoakSession& session, SoakRun& run) {
  for (PushedOff& off : run.pushed_off) {
    if (off.model_id.empty()) continue;
    const json events = session.Get("/v1/events?type=disappeared&object=" + off.model_id)["events"];
    if (!events.empty()) off.gone_tick = events.front()["tick"].get<std::int64_t>();
  }
}

}  // namespace

SoakRun RunSoak(std::uint64_t seed, int commands, const std::filesystem::path& folder, const TabletopSpread& spread) {
  const Scene scene = RandomTabletop(seed, spread);
  const std::filesystem::path episode = folder / (scene.name + ".db");
  SoakSession session(scene, seed, episode);
  auto truth = TruthFile::Open(TruthPathFor(episode));
  if (!truth) throw std::runtime_error(truth.error());
  const TruthScene view = PlantTruthScene();
  Survey(session, spread);
  SoakRun run;
  run.seed = seed;
  run.tokens = static_cast<int>(scene.objects.size());
  std::mt19937_64 random(seed + 0x50A4);
  std::map<std::string, int> true_of_model;
  PickedAt picked_at;
  Picture before = TakePicture(session, *truth, view);
  for (int i = 0; i < commands; ++i) {
    const PlannedCommand planned = NextCommand(random, before.model, before.held, spread);
    CommandRecord record = Carry(session, planned);
    Picture after = TakePicture(session, *truth, view);
    Score(record, planned, before, after, *truth, view.arm, picked_at);
    Measure(record, after, view, true_of_model, run);
    NoteLeavingTheTable(before, after, view, *truth, run);
    NoteLooksThere(before, after, view, *truth, run, record);
    run.commands.push_back(std::move(record));
    before = std::move(after);
  }
  TimeTheNotices(session, run);
  session.Finish();
  return run;
}

}  // namespace simrip
