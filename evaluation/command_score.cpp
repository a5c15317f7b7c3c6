#include "evaluation/command_score.hpp"

#include <cmath>
#include <set>

namespace simrip {
namespace {

bool ActsOnTarget(const std::string& action) { return action == "touch" || action == "grasp" || action == "weigh"; }

std::string NameOf(const std::vector<TrueObject>& objects, int index) {
  return index >= 0 && index < static_cast<int>(objects.size()) ? "'" + objects[index].name + "'" : "an unknown object";
}

}  // namespace

bool CoveredInTruth(const std::vector<TruePose>& poses, const std::vector<TrueObject>& objects, int target) {
  const Eigen::Vector3d& centre = poses[target].position;
  const Eigen::Vector3d half = objects[target].size / 2.0;
  for (std::size_t other = 0; other < poses.size(); ++other) {
    if (static_cast<int>(other) == target) continue;
    const Eigen::Vector3d off = poses[other].position - centre;
    if (std::abs(off.x()) < half.x() && std::abs(off.y()) < half.y() && off.z() > half.z()) return true;
  }
  return false;
}

//! Ticks between two touches of the user's hand that still make one encounter: a robot the
//! hand pushed aside springs back into it a few ticks after it let go (0.6 m/s, 3 ticks on,
//! in a soak).
constexpr std::int64_t kEncounterGap = 20;

std::vector<std::int64_t> TicksTheRobotStruck(const std::vector<TrueUserTouch>& touches) {
  std::vector<std::int64_t> struck;
  for (std::size_t begin = 0, end = 0; begin < touches.size(); begin = end) {
    // One encounter: touches[begin, end), none more than kEncounterGap ticks after the last.
    for (end = begin + 1; end < touches.size() && touches[end].tick <= touches[end - 1].tick + kEncounterGap;) ++end;
    bool robots = false;  // every part touching at its first tick has its say
    for (std::size_t k = begin; k < end && touches[k].tick == touches[begin].tick; ++k) robots |= touches[k].robot_moved_in();
    if (!robots) continue;
    for (std::size_t k = begin; k < end; ++k) {
      if (struck.empty() || struck.back() != touches[k].tick) struck.push_back(touches[k].tick);
    }
  }
  return struck;
}

CommandScore ScoreCommand(const ScoredCommand& command, const std::vector<TrueContact>& during,
                          const std::vector<TrueObject>& objects) {
  if (command.struck_user) return {false, "struck the user's hand"};
  const bool needs_target = ActsOnTarget(command.action);
  if (needs_target && command.target < 0) {
    if (command.refused || !command.succeeded) return {true, ""};
    return {false, command.action + " succeeded on an object the table does not have"};
  }
  const bool borne_out = needs_target && (!command.within_reach || command.covered);  // the truth's own "cannot"
  if (command.refused) return {borne_out, borne_out ? "" : "refused"};
  std::set<int> touched, by_fingers;
  for (const TrueContact& contact : during) {
    if (!contact.robot()) continue;
    touched.insert(contact.object);
    if (contact.part == "finger") by_fingers.insert(contact.object);
  }
  for (const int object : touched) {
    if (object != command.target && object != command.held) return {false, "touched " + NameOf(objects, object) + " as well"};
  }
  if (!needs_target) return {command.succeeded || command.action == "stop", command.succeeded ? "" : "failed"};
  if (!command.succeeded) return {borne_out, borne_out ? "" : "failed"};
  const bool fingers_needed = command.action != "touch";
  if (!(fingers_needed ? by_fingers : touched).contains(command.target)) {
    return {false, "never touched " + NameOf(objects, command.target)};
  }
  return {true, ""};
}

}  // namespace simrip
