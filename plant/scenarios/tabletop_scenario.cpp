// SimRip — running a scene: its objects and seat in the plant, its script's actions as they fall
// due, the robot's queue of procedures, step by step.
#include "plant/scenarios/tabletop_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "plant/scenarios/layout.hpp"

namespace simrip {
namespace {

PlantObjectSpec RestingOnTable(const SceneObject& object) {
  PlantObjectSpec spec;
  spec.name = object.name;
  spec.shape = object.shape;
  spec.size = object.size;
  spec.mass = object.mass;
  spec.colour = object.colour;
  spec.position = Eigen::Vector3d(object.position.x(), object.position.y(), object.size.z() / 2.0);
  spec.velocity = object.velocity;
  return spec;
}

//! m a pushed or dragged object's centre may sit off its resting height and still count as lying on the table.
constexpr double kRestingSlack = 0.01;

bool NamesObject(SceneAction::Kind kind) {
  return kind == SceneAction::Kind::kPush || kind == SceneAction::Kind::kDrag || kind == SceneAction::Kind::kWeigh;
}

}  // namespace

PlantConfig TabletopScenario::ConfigFor(const Scene& scene, std::uint64_t seed) {
  PlantConfig config;
  config.seed = seed;
  config.initial_angles = WatchPose(config.arm, scene.look_at);
  config.user = UserSeatedAt(scene.seat);
  config.light = scene.light;
  config.light_changes = scene.light_changes;
  config.camera_drift = scene.camera_drift;
  return config;
}

TabletopScenario::TabletopScenario(const Scene& scene, std::uint64_t seed)
    : scene_(scene),
      plant_(ConfigFor(scene_, seed)),
      controller_(plant_.config().arm, plant_.sensors()),
      skills_(controller_),
      user_(plant_.config().user) {
  skills_.WatchForHand(&hand_watch_);
  for (const SceneObject& object : scene_.objects) plant_.AddObject(RestingOnTable(object));
  for (std::size_t i = 0; i < scene_.actions.size(); ++i) {
    const SceneAction& action = scene_.actions[i];
    ObjectFor(action);  // a missing object fails now, not mid-run
    if (action.at == 0.0) {
      Perform(action);
    } else {
      later_.emplace_back(std::llround(action.at / kControlPeriodSeconds), i);
    }
  }
  // Stable: actions due on the same step keep the scene's order.
  std::ranges::stable_sort(later_, {}, &std::pair<std::int64_t, std::size_t>::first);
}

TabletopScenario::~TabletopScenario() = default;

const SceneObject* TabletopScenario::ObjectFor(const SceneAction& action) const {
  if (!NamesObject(action.kind)) return nullptr;
  const auto it = std::ranges::find(scene_.objects, action.object, &SceneObject::name);
  if (it == scene_.objects.end()) {
    std::string message = "the scene has no object named '";
    message += action.object;
    message += "'";
    throw std::invalid_argument(message);
  }
  return &*it;
}

void TabletopScenario::Perform(const SceneAction& action) {
  using Kind = SceneAction::Kind;
  switch (action.kind) {
    case Kind::kPush:
    case Kind::kDrag: {
      const std::optional<SceneObject> lying = WhereItLies(*ObjectFor(action));
      if (lying) user_.Perform(action, &*lying, plant_.user());
      return;
    }
    case Kind::kUserWait:
    case Kind::kHover:
    case Kind::kMoveSeat:
      user_.Perform(action, nullptr, plant_.user());
      return;
    case Kind::kRobotWait:
      QueueRobot([seconds = action.seconds](Skills& skills) { return skills.Pause(seconds); });
      return;
    case Kind::kLookAt:
      QueueRobot([point = action.point](Skills& skills) { return skills.LookAt(point); });
      return;
    case Kind::kWeigh: {
      const SceneObject& object = *ObjectFor(action);
      const Eigen::Vector3d centre(object.position.x(), object.position.y(), object.size.z() / 2.0);
      QueueRobot([centre, size = object.size](Skills& skills) { return skills.Weigh(centre, size); });
      return;
    }
  }
}

std::optional<SceneObject> TabletopScenario::WhereItLies(const SceneObject& object) const {
  const auto index = static_cast<PlantObjectIndex>(&object - scene_.objects.data());
  const Eigen::Vector3d at = PlantTruth(plant_).object(index).position;
  const Eigen::Vector3d& table = plant_.config().table_size;
  const bool on_top = std::abs(at.x()) <= table.x() / 2.0 && std::abs(at.y()) <= table.y() / 2.0;
  if (!on_top || std::abs(at.z() - object.size.z() / 2.0) > kRestingSlack) return std::nullopt;
  SceneObject lying = object;
  lying.position = at.head<2>();
  return lying;
}

void TabletopScenario::QueueRobot(std::function<std::unique_ptr<Procedure>(Skills&)> make) {
  queue_.push_back(std::move(make));
}

std::vector<SceneAction> TabletopScenario::TakeRobotScript() {
  if (steps_ != 0) throw std::logic_error("TabletopScenario::TakeRobotScript after the first step");
  std::vector<SceneAction> robot;
  for (const SceneAction& action : scene_.actions) {
    if (action.at == 0.0 && !IsUserAction(action.kind)) robot.push_back(action);
  }
  queue_.clear();  // the actions at 0 queued by the constructor
  std::erase_if(later_, [&](const std::pair<std::int64_t, std::size_t>& due) {
    const SceneAction& action = scene_.actions[due.second];
    if (IsUserAction(action.kind)) return false;
    robot.push_back(action);
    return true;
  });
  return robot;
}

bool TabletopScenario::TryRun(std::function<std::unique_ptr<Procedure>(Skills&)> make,
                              std::function<void(const RobotRecord&)> done) {
  if (robot_busy()) return false;
  procedure_ = make(skills_);
  on_done_ = std::move(done);
  return true;
}

void TabletopScenario::Step() {
  for (; next_later_ < later_.size() && later_[next_later_].first <= steps_; ++next_later_) {
    Perform(scene_.actions[later_[next_later_].second]);
  }
  if (!procedure_ && !queue_.empty()) {
    procedure_ = queue_.front()(skills_);
    queue_.pop_front();
  }
  ActuatorCommand command;
  if (procedure_) {
    command = procedure_->Tick(plant_.sensors());
    if (procedure_->done()) {
      log_.push_back({procedure_->name(), *procedure_->outcome(), steps_});
      procedure_.reset();
      if (auto done = std::exchange(on_done_, nullptr)) done(log_.back());
    }
  } else {
    command = controller_.Tick(plant_.sensors());
  }
  plant_.Step(command);
  ++steps_;
}

bool TabletopScenario::script_running() const {
  const auto holds_the_clock = [this](const std::pair<std::int64_t, std::size_t>& due) {
    return !scene_.actions[due.second].amid_commands;
  };
  const bool due = std::any_of(later_.begin() + static_cast<std::ptrdiff_t>(next_later_), later_.end(), holds_the_clock);
  return due || !plant_.user().idle() || robot_busy();
}

bool TabletopScenario::StopRobot(const std::string& reason) {
  if (!robot_busy()) return false;
  queue_.clear();
  controller_.Hold();
  if (!procedure_) return true;
  log_.push_back({procedure_->name(), ProcedureOutcome{ProcedureStatus::kFailed, reason, 0.0, 0.0}, steps_});
  procedure_.reset();
  if (auto done = std::exchange(on_done_, nullptr)) done(log_.back());
  return true;
}

void TabletopScenario::RunUntil(double seconds) {
  const auto end = static_cast<std::int64_t>(std::llround(seconds / kControlPeriodSeconds));
  while (steps_ < end) Step();
}

}  // namespace simrip
